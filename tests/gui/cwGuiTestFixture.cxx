#include "cwGuiTestFixture.h"

#include "cwDisplay.h"
#include "cwModel.h"
#include "cwModelReader.h"
#include "cwModelWriter.h"
#include "cwRig.h"
#include "cwRigModel.h"

#include <QElapsedTimer>
#include <QSettings>
#include <QSurfaceFormat>
#include <QTest>

#include <QVTKOpenGLNativeWidget.h>
#include <vtkOpenGLRenderWindow.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <unistd.h>

namespace cwtest
{

int RunGuiTests(int argc, char** argv, const GuiTestOptions& options)
{
  ::testing::InitGoogleTest(&argc, argv);
  bool listing = false;
  for (int i = 1; i < argc; ++i)
  {
    listing = listing || std::string(argv[i]).rfind("--gtest_list_tests", 0) == 0;
  }
  if (listing)
  {
    return RUN_ALL_TESTS();
  }
  const std::string why = cw::EnsureDisplay();
  if (!why.empty())
  {
    std::cerr << options.Program << ": " << why << "\n";
    return 1;
  }
  cw::UseSoftwareRendering();
  vtkOpenGLRenderWindow::SetGlobalMaximumNumberOfMultiSamples(0);
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  // Settings of the tests never touch the user's: their own names, in the build tree, one
  // folder per process (ctest -j runs the tests of one program in parallel processes).
  const std::string settings = std::string(CUTAWAY_BINARY_DIR) + "/test-tmp/" +
    options.SettingsTag + "-settings-" + std::to_string(::getpid());
  QSettings::setDefaultFormat(QSettings::IniFormat);
  QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, QString::fromStdString(settings));
  QApplication app(argc, argv);
  QApplication::setOrganizationName("CutawayTest");
  QApplication::setApplicationName(options.Application);
  if (options.ClearSettings)
  {
    QSettings().clear();
  }
  const int result = RUN_ALL_TESTS();
  std::error_code ec;
  std::filesystem::remove_all(settings, ec);
  return result;
}

std::string GuiOutputDir()
{
  return std::string(CUTAWAY_BINARY_DIR) + "/test-output/gui";
}

void Screenshot(QWidget* w, const std::string& name)
{
  std::filesystem::create_directories(GuiOutputDir());
  QCoreApplication::processEvents(); // widgets added to layouts are shown by queued calls
  EXPECT_TRUE(w->grab().save(QString::fromStdString(GuiOutputDir() + "/" + name + ".png")));
}

long DifferentPixels(vtkImageData* a, vtkImageData* b, int tolerance)
{
  int da[3], db[3];
  a->GetDimensions(da);
  b->GetDimensions(db);
  if (da[0] != db[0] || da[1] != db[1])
  {
    return -1;
  }
  const auto* pa = static_cast<unsigned char*>(a->GetScalarPointer());
  const auto* pb = static_cast<unsigned char*>(b->GetScalarPointer());
  const int na = a->GetNumberOfScalarComponents(), nb = b->GetNumberOfScalarComponents();
  long n = 0;
  for (long i = 0; i < long(da[0]) * da[1]; ++i)
  {
    for (int k = 0; k < 3; ++k)
    {
      if (std::abs(int(pa[i * na + k]) - int(pb[i * nb + k])) > tolerance)
      {
        ++n;
        break;
      }
    }
  }
  return n;
}

bool WaitFor(const std::function<bool()>& done, int timeoutMs)
{
  QElapsedTimer t;
  t.start();
  while (!done())
  {
    if (t.elapsed() > timeoutMs)
    {
      return false;
    }
    QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
  }
  return true;
}

bool ShowActive(QWidget* w, int width, int height)
{
  w->resize(width, height);
  w->show();
  if (!QTest::qWaitForWindowExposed(w))
  {
    return false;
  }
  QApplication::setActiveWindow(w);
  return true;
}

void WriteKneeSubset(
  const std::string& knee, const std::string& dir, std::string* model, std::string* rig)
{
  std::filesystem::create_directories(dir);
  auto source = cw::ReadModel(knee);
  std::vector<cw::RawPart> parts;
  for (unsigned int i : { 2u, 15u, 17u })
  {
    cw::RawPart p;
    p.Name = cw::GetPartName(source, i);
    p.Mesh = cw::GetPartMesh(source, i);
    parts.push_back(p);
  }
  *model = dir + "/knee-subset.glb";
  cw::WriteModel(cw::BuildModel(parts), *model);
  *rig = dir + "/knee-subset.rig.json";
  cw::WriteRig(cw::RigModel(cw::ReadModel(*model), *model), *rig);
}

} // namespace cwtest
