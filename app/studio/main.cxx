// `cutaway-studio [MODEL] [--screenshot OUT.png]`: Cutaway Studio (Li et al. 2007, sections 6
// and 7). MODEL may be a model file or folder, a rig or a pipeline JSON. --screenshot opens
// MODEL, saves a picture of the whole window and exits (on a private Xvfb when DISPLAY is
// unset), for documentation and checks on headless machines.
#include "cwDisplay.h"
#include "qCwAutosave.h"
#include "qCwStudioWindow.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QSurfaceFormat>
#include <QTimer>

#include <QVTKOpenGLNativeWidget.h>
#include <vtkOpenGLRenderWindow.h>

#include <cstdlib>
#include <iostream>

int main(int argc, char** argv)
{
  bool screenshot = false;
  for (int i = 1; i < argc; ++i)
  {
    screenshot = screenshot || std::string(argv[i]) == "--screenshot";
  }
  if (screenshot && !std::getenv("DISPLAY"))
  {
    const std::string why = cw::EnsureDisplay();
    if (!why.empty())
    {
      std::cerr << "cutaway-studio: error: " << why << "\n";
      return 5;
    }
    cw::UseSoftwareRendering();
  }
  // Before QApplication: the GL format every QVTKOpenGLNativeWidget needs; no multisampling,
  // so the view matches the offscreen renders pixel for pixel.
  vtkOpenGLRenderWindow::SetGlobalMaximumNumberOfMultiSamples(0);
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication app(argc, argv);
  QApplication::setOrganizationName("Cutaway");
  QApplication::setApplicationName("Cutaway Studio");
  QApplication::setApplicationVersion("0.1.0");

  QCommandLineParser parser;
  parser.setApplicationDescription(
    "Cutaway Studio: author rigs, browse cutaways, compose pipelines");
  parser.addHelpOption();
  parser.addVersionOption();
  parser.addPositionalArgument("MODEL", "Model file or folder, rig or pipeline JSON to open");
  QCommandLineOption shot("screenshot", "Save a picture of the window to FILE and exit", "FILE");
  parser.addOption(shot);
  parser.process(app);

  qCwStudioWindow window;
  window.show();
  // Crash safety (issue 11): autosave this session; offer the work of a crashed one first
  // (recovered work wins over the file on the command line, which is then not opened).
  qCwAutosave autosave(window.controller());
  bool recovered = false;
  if (!parser.isSet(shot))
  {
    if (autosave.start())
    {
      recovered = autosave.offerRecovery(&window);
    }
    else
    {
      std::cerr << "cutaway-studio: warning: no autosave: " << autosave.lastError().toStdString()
                << "\n";
    }
  }
  const QStringList args = parser.positionalArguments();
  if (!recovered && !args.isEmpty() && !window.openFile(args.front()) && parser.isSet(shot))
  {
    std::cerr << "cutaway-studio: error: " << window.controller()->lastError().toStdString()
              << "\n";
    return 3;
  }
  if (parser.isSet(shot))
  {
    QTimer::singleShot(0, &window,
      [&]()
      {
        window.rebuildSceneNow();
        const bool ok = window.grab().save(parser.value(shot));
        app.exit(ok ? 0 : 4);
      });
  }
  const int rc = app.exec();
  autosave.finish(); // a clean exit: no recovery offered next time
  return rc;
}
