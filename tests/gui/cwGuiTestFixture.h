// The shared set-up of the studio's GUI tests (tests/gui/test_*.cxx): the gtest main() that
// starts the private Xvfb and a QApplication with test-only settings, and the helpers every
// GUI test file used to copy (screenshots, pixel differences, waiting on the event loop,
// synthesized mouse moves). Link cwguitest and end the test file with CW_GUI_TEST_MAIN.
#ifndef cwGuiTestFixture_h
#define cwGuiTestFixture_h

#include <QApplication>
#include <QMouseEvent>
#include <QWidget>

#include <vtkImageData.h>

#include <functional>
#include <string>

namespace cwtest
{

#if defined(__SANITIZE_ADDRESS__)
constexpr bool Sanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool Sanitized = true;
#else
constexpr bool Sanitized = false;
#endif
#else
constexpr bool Sanitized = false;
#endif

/// How a GUI test program starts.
struct GuiTestOptions
{
  const char* Program = "test_gui";    ///< names it in the message when no display answers
  const char* Application = "GuiTest"; ///< QApplication's name (the settings file's name)
  const char* SettingsTag = "gui";     ///< settings in <build>/test-tmp/<tag>-settings-<pid>
  bool ClearSettings = true;           ///< start from empty settings
};

/// The gtest main of a GUI test program: --gtest_list_tests runs without a display (ctest's
/// discovery); otherwise cw::EnsureDisplay (the private Xvfb when DISPLAY is unset), software
/// rendering without multisampling, QVTKOpenGLNativeWidget's surface format, settings of the
/// tests' own in the build tree (one folder per process: ctest -j runs the tests of one program
/// in parallel processes), then RUN_ALL_TESTS. Returns 1 when no display can be had.
int RunGuiTests(int argc, char** argv, const GuiTestOptions& options);

/// <build>/test-output/gui: the GUI tests' screenshots and scratch models.
std::string GuiOutputDir();

/// Saves w's picture as GuiOutputDir()/name.png (after the queued show events ran).
void Screenshot(QWidget* w, const std::string& name);

/// Pixels (RGB, whatever the images' component counts) whose channels differ by more than
/// tolerance in some channel; -1 when the sizes differ.
long DifferentPixels(vtkImageData* a, vtkImageData* b, int tolerance = 30);

/// Processes events until done() or timeoutMs; false on timeout.
bool WaitFor(const std::function<bool()>& done, int timeoutMs = 30000);

/// Resizes w, shows it, waits until it is exposed and makes it the active window (Xvfb has no
/// window manager to activate it; window shortcuts such as Ctrl+Z need an active window).
/// False when it was not exposed in time.
bool ShowActive(QWidget* w, int width, int height);

/// Three parts of the knee sample (2, 15, 17: a tube and two boxes) as their own model
/// dir/knee-subset.glb, and its rig dir/knee-subset.rig.json made by the library the CLI uses:
/// a rigged document that is quick to load (and to auto-rig under the sanitizers).
void WriteKneeSubset(
  const std::string& knee, const std::string& dir, std::string* model, std::string* rig);

/// A mouse move to pos (widget coordinates) with buttons held. QTest::mouseMove on a QWidget in
/// Qt 5 moves the real cursor (QCursor::setPos) and lets the X server deliver the motion: on a
/// busy machine the motion can arrive after the release, so a drag became a click (a flaky
/// test under CI load). Sending the QMouseEvent directly is synchronous and deterministic.
inline void MoveMouse(
  QWidget* widget, QPoint pos, Qt::MouseButtons held, Qt::KeyboardModifiers mods = Qt::NoModifier)
{
  QMouseEvent move(
    QEvent::MouseMove, QPointF(pos), QPointF(widget->mapToGlobal(pos)), Qt::NoButton, held, mods);
  QApplication::sendEvent(widget, &move);
}

} // namespace cwtest

/// The main() of a GUI test program (see cwtest::RunGuiTests).
#define CW_GUI_TEST_MAIN(...)                                                                      \
  int main(int argc, char** argv)                                                                  \
  {                                                                                                \
    return cwtest::RunGuiTests(argc, argv, cwtest::GuiTestOptions{ __VA_ARGS__ });                 \
  }

#endif
