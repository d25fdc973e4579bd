// An X display for offscreen rendering. Debian's VTK 9.1 is built for X only (no OSMesa, no
// EGL), so headless renders go through Mesa's llvmpipe on an Xvfb server. Programs that render
// call EnsureDisplay() first: with no DISPLAY set it starts a private Xvfb (choosing a free
// display number itself via -displayfd), points DISPLAY at it and stops it at exit, so users
// and tests never have to wrap commands in xvfb-run.
#ifndef cwDisplay_h
#define cwDisplay_h

#include "cwrender_export.h"

#include <string>

namespace cw
{

/// Makes sure DISPLAY names a usable X server: one that answers, else a private Xvfb. Returns
/// "" on success, else a one-line reason (Xvfb not installed, did not start, ...). Safe to
/// call more than once.
CWRENDER_EXPORT std::string EnsureDisplay();

/// True when an X server answers at `name` (null: $DISPLAY; false when that is unset). Cheap: one
/// connection, closed at once. For programs that need a display they cannot make themselves
/// (the studio's window) and must say so instead of letting Qt abort.
CWRENDER_EXPORT bool DisplayAnswers(const char* name = nullptr);

/// Forces software rendering through Mesa's llvmpipe, so every machine draws the same image
/// (set before the first render window is created). Respects a user's LIBGL_ALWAYS_SOFTWARE.
CWRENDER_EXPORT void UseSoftwareRendering();

} // namespace cw

#endif
