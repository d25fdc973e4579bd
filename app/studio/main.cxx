// `cutaway-studio [MODEL] [--screenshot OUT.png]`: Cutaway Studio (Li et al. 2007, sections 6
// and 7). MODEL may be a model file or folder, a rig or a pipeline JSON. --screenshot opens
// MODEL, saves a picture of the whole window and exits (on a private Xvfb when DISPLAY is
// unset), for documentation and checks on headless machines.
//
// Exit codes (as the `cutaway` CLI's): 0 ok, 2 usage, 3 bad input (--screenshot), 4 the
// screenshot could not be written, 5 no display. The command line is read before any GUI
// starts, so --help, --version and usage errors work without a display, and a missing display
// is an error message and exit 5, not Qt's abort ("could not connect to display").
#include "cwDisplay.h"
#include "cwResourceLimits.h"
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

namespace
{

/// The options; Qt's own (QApplication strips them: -platform, -style, -display, ...) are
/// known but hidden, so the first parse, before QApplication, does not call them errors.
struct StudioOptions
{
  QCommandLineOption Help{ QStringList{ "h", "help" }, "Displays help on commandline options." };
  QCommandLineOption Version{ QStringList{ "v", "version" }, "Displays version information." };
  QCommandLineOption Shot{ "screenshot", "Save a picture of the window to FILE and exit", "FILE" };
  QCommandLineOption Display{ "display", "The X display to use (Qt's option)", "DISPLAY" };
  QCommandLineOption Platform{ "platform", "Qt's platform plug-in", "NAME" };
  std::vector<QCommandLineOption> QtOptions;

  void AddTo(QCommandLineParser& parser)
  {
    parser.setApplicationDescription(
      "Cutaway Studio: author rigs, browse cutaways, compose pipelines");
    parser.setSingleDashWordOptionMode(QCommandLineParser::ParseAsLongOptions); // -platform
    parser.addOption(this->Help);
    parser.addOption(this->Version);
    parser.addPositionalArgument(
      "MODEL", "Model file or folder, rig or pipeline JSON to open", "[MODEL]");
    parser.addOption(this->Shot);
    for (const char* name : { "platformpluginpath", "platformtheme", "plugin", "qwindowgeometry",
           "qwindowicon", "qwindowtitle", "style", "stylesheet", "session", "geometry", "title",
           "name", "qmljsdebugger" })
    {
      this->QtOptions.emplace_back(QString(name), QString("Qt's option"), QString("VALUE"));
    }
    for (const char* name : { "reverse", "widgetcount", "sync", "nograb", "dograb" })
    {
      this->QtOptions.emplace_back(QString(name), QString("Qt's option"));
    }
    this->QtOptions.push_back(this->Display);
    this->QtOptions.push_back(this->Platform);
    for (QCommandLineOption& o : this->QtOptions)
    {
      o.setFlags(QCommandLineOption::HiddenFromHelp);
      parser.addOption(o);
    }
  }
};

/// Why the studio has no display to open its window on, or "" when it has one (or the user
/// chose a Qt platform, which then decides).
std::string NoDisplayReason(const QCommandLineParser& parser, const StudioOptions& o)
{
  const char* platform = std::getenv("QT_QPA_PLATFORM");
  if ((platform && *platform) || parser.isSet(o.Platform))
  {
    return std::string();
  }
  if (parser.isSet(o.Display))
  {
    const std::string name = parser.value(o.Display).toStdString();
    return cw::DisplayAnswers(name.c_str())
      ? std::string()
      : "cannot connect to the X display '" + name + "' (-display)";
  }
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display)
  {
    return "no display: DISPLAY is not set";
  }
  return cw::DisplayAnswers() ? std::string()
                              : "cannot connect to the X display '" + std::string(display) +
      "' (DISPLAY): no X server answers there";
}

} // namespace

int main(int argc, char** argv)
{
  // Picture-sized buffers made and dropped in loops (an Expose's occlusion graphs) reuse
  // memory instead of faulting it in; at most 256 MB freed is kept (the studio runs for hours).
  cw::KeepFreedMemoryForReuse(std::size_t(256) << 20);
  QCoreApplication::setOrganizationName("Cutaway");
  QCoreApplication::setApplicationName("Cutaway Studio");
  QCoreApplication::setApplicationVersion(CUTAWAY_VERSION);
  // The command line first, with no GUI (QApplication aborts without a display).
  QCommandLineParser parser;
  StudioOptions options;
  options.AddTo(parser);
  {
    QStringList args;
    for (int i = 0; i < argc; ++i)
    {
      args << QString::fromLocal8Bit(argv[i]);
    }
    if (!parser.parse(args))
    {
      std::cerr << "cutaway-studio: error: " << parser.errorText().toStdString()
                << "\nRun 'cutaway-studio --help' for the options.\n";
      return 2;
    }
  }
  if (parser.isSet(options.Help))
  {
    QCoreApplication core(argc, argv); // the usage line names the program as it was run
    std::cout << parser.helpText().toStdString() << "\nExit codes: 0 ok, 2 usage, 3 bad input "
              << "(--screenshot), 4 the screenshot not written, 5 no display.\n";
    return 0;
  }
  if (parser.isSet(options.Version))
  {
    std::cout << "cutaway-studio " << QCoreApplication::applicationVersion().toStdString() << "\n";
    return 0;
  }
  if (parser.positionalArguments().size() > 1)
  {
    std::cerr << "cutaway-studio: error: one MODEL at most (got "
              << parser.positionalArguments().size()
              << ")\nRun 'cutaway-studio --help' for the options.\n";
    return 2;
  }
  const std::string noDisplay = NoDisplayReason(parser, options);
  if (parser.isSet(options.Shot) && !noDisplay.empty() && !parser.isSet(options.Display))
  {
    // A screenshot needs no user's display: a private Xvfb (also when DISPLAY is stale).
    const std::string why = cw::EnsureDisplay();
    if (!why.empty())
    {
      std::cerr << "cutaway-studio: error: " << why << "\n";
      return 5;
    }
    cw::UseSoftwareRendering();
  }
  else
  {
    const std::string& why = noDisplay;
    if (!why.empty())
    {
      std::cerr << "cutaway-studio: error: " << why
                << "\nThe studio needs a window. Without a display, `cutaway-studio MODEL "
                   "--screenshot OUT.png` saves a picture of it (on a private Xvfb) and `cutaway "
                   "render` renders models.\n";
      return 5;
    }
  }
  // Before QApplication: the GL format every QVTKOpenGLNativeWidget needs; no multisampling,
  // so the view matches the offscreen renders pixel for pixel.
  vtkOpenGLRenderWindow::SetGlobalMaximumNumberOfMultiSamples(0);
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication app(argc, argv);
  parser.process(app); // again, on the arguments Qt left (it strips its own)
  const QCommandLineOption& shot = options.Shot;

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
    // The open rebuilt the scene already; the grab draws it (the view's paint), once — a
    // rebuild here drew the whole model a second time (issue 7).
    QTimer::singleShot(0, &window,
      [&]()
      {
        const bool ok = window.grab().save(parser.value(shot));
        app.exit(ok ? 0 : 4);
      });
  }
  const int rc = app.exec();
  autosave.finish(); // a clean exit: no recovery offered next time
  return rc;
}
