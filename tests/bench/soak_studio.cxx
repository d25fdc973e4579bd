// The GUI soak of issue 11 (item 5): a scripted Cutaway Studio session on the knee sample,
// 1,000 random cut drags with the Cut tool (synthesized mouse events), random undo and redo,
// an Expose of the anterior cruciate ligament every 100 drags; RSS sampled every 50 drags.
// Passes (exit 0) when the peak after the warm-up (300 drags, when the 100-step undo history is
// full) stays within 10% of the RSS at the end of the warm-up. Prints the memory curve. Not part of
// ctest (minutes); the short version is the GUI test StudioCuts.ShortSoakKeepsMemoryFlat. Run:
// build/tests/bench/soak_studio [DRAGS [SAMPLE_EVERY [EXPOSE_EVERY [WIDTHxHEIGHT]]]]
// (`./dev leakcheck` runs 20 drags with an Expose at the 10th under heaptrack.)
#include "cwDisplay.h"
#include "cwModelReader.h"
#include "cwRig.h"
#include "cwRigModel.h"
#include "studio_script.h"

#include <QApplication>
#include <QSettings>
#include <QSurfaceFormat>

#include <QVTKOpenGLNativeWidget.h>
#include <vtkOpenGLRenderWindow.h>

#include <cstdio>
#include <iostream>

int main(int argc, char** argv)
{
  const std::string why = cw::EnsureDisplay();
  if (!why.empty())
  {
    std::cerr << "soak_studio: " << why << "\n";
    return 5;
  }
  cw::UseSoftwareRendering();
  vtkOpenGLRenderWindow::SetGlobalMaximumNumberOfMultiSamples(0);
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QSettings::setDefaultFormat(QSettings::IniFormat);
  QSettings::setPath(QSettings::IniFormat, QSettings::UserScope,
    QString::fromStdString(std::string(CUTAWAY_BINARY_DIR) + "/test-tmp/soak-settings"));
  QApplication app(argc, argv);
  QApplication::setOrganizationName("CutawaySoak");
  QApplication::setApplicationName("StudioSoak");
  cwstudio::SoakOptions options;
  if (argc > 1)
  {
    options.Drags = std::max(1, std::atoi(argv[1]));
    options.WarmUp = std::min(options.WarmUp, options.Drags / 5);
  }
  if (argc > 2)
  {
    options.SampleEvery = std::max(1, std::atoi(argv[2]));
  }
  if (argc > 3)
  {
    options.ExposeEvery = std::max(0, std::atoi(argv[3]));
  }
  const std::string knee = std::string(CUTAWAY_RESOURCES) + "/knee-sample/knee-sample.mrml";
  const std::string rig = std::string(CUTAWAY_BINARY_DIR) + "/test-tmp/soak-knee.rig.json";
  cw::WriteRig(cw::RigModel(cw::ReadModel(knee), knee), rig);
  int width = 1280, height = 800;
  if (argc > 4 && std::sscanf(argv[4], "%dx%d", &width, &height) != 2)
  {
    std::cerr << "soak_studio: the window size is WIDTHxHEIGHT, not " << argv[4] << "\n";
    return 2;
  }
  qCwStudioWindow w;
  w.resize(width, height);
  w.show();
  QCoreApplication::processEvents();
  if (!w.openFile(QString::fromStdString(knee)) || !w.openFile(QString::fromStdString(rig)))
  {
    std::cerr << "soak_studio: " << w.controller()->lastError().toStdString() << "\n";
    return 3;
  }
  w.controller()->moveCamera(
    cw::ReadCamera(std::string(CUTAWAY_RESOURCES) + "/knee-sample/anterolateral.camera.json"));
  std::cout << "drag,rss_kb" << std::endl;
  options.OnSample = [](int drag, long kb) { std::cout << drag << "," << kb << std::endl; };
  const cwstudio::SoakReport r = cwstudio::RunSoak(&w, options);
  std::cout << "drags " << options.Drags << " (" << r.Drags << " changed a cut), exposes "
            << r.Exposes << ", undos " << r.Undos << ", redos " << r.Redos << ", " << r.Seconds
            << " s\n"
            << "RSS start " << r.Start << " kB, after warm-up (" << options.WarmUp << " drags) "
            << r.AfterWarmUp << " kB, peak after warm-up " << r.PeakAfterWarmUp << " kB, peak "
            << r.Peak << " kB, end " << r.End << " kB\n";
  if (!r.Error.empty())
  {
    std::cerr << "soak_studio: " << r.Error << "\n";
    return 1;
  }
  const bool flat = r.PeakAfterWarmUp <= 1.10 * r.AfterWarmUp;
  std::cout << (flat ? "PASS" : "FAIL") << ": peak after warm-up "
            << 100.0 * (double(r.PeakAfterWarmUp) / double(r.AfterWarmUp) - 1.0)
            << "% over the warm-up RSS (limit 10%)\n";
  if (options.WarmUp < cwstudio::SoakOptions().WarmUp)
  {
    // Short runs warm up for a fifth of their drags: the undo history is not full by then, so
    // memory still grows with it and the verdict says little.
    std::cout << "note: the warm-up (" << options.WarmUp << " drags) is shorter than the "
              << cwstudio::SoakOptions().WarmUp
              << " drags that fill the 100-step undo history; growth after it is expected\n";
  }
  return flat ? 0 : 1;
}
