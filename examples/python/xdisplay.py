"""An X display for the examples that render (the engine filters' ID renders, pictures):
Debian's VTK is X only. ensure() keeps the caller's DISPLAY, else starts a private Xvfb that
chooses its own display number (-displayfd), points DISPLAY at it and stops it at exit, as
widgets/render/cwDisplay.h's EnsureDisplay does for the C++ programs; like them it asks Mesa
for its software renderer. Import it before the first render window is made.

ensure(outlive_interpreter=True) is for pvbatch and pvpython (paraview/tests): ParaView closes
its render windows after the interpreter's atexit handlers have run, and X's "fatal IO error"
ends the process with status 1 when the server went first; so the server is stopped by a
small watcher once this process is gone instead."""
import atexit
import os
import subprocess


def ensure(outlive_interpreter=False):
    if os.environ.get("DISPLAY"):
        return os.environ["DISPLAY"]
    read, write = os.pipe()
    try:
        xvfb = subprocess.Popen(
            ["Xvfb", "-displayfd", str(write), "-screen", "0", "1280x1024x24", "-nolisten", "tcp",
             # -noreset: without it the server resets when its last client leaves (a render
             # window closed), and a window opened during the reset gets "bad X server
             # connection" (seen in 2 of 5 runs). cwDisplay.cxx passes it too.
             "-noreset"],
            pass_fds=(write,), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    except FileNotFoundError:
        raise SystemExit("no DISPLAY and no Xvfb: install the xvfb package or set DISPLAY")
    finally:
        os.close(write)
    with os.fdopen(read) as f:
        number = f.readline().strip()
    if not number:
        xvfb.kill()
        raise SystemExit(f"no DISPLAY, and Xvfb did not start (exit status {xvfb.wait()})")
    if outlive_interpreter:
        subprocess.Popen(
            ["sh", "-c", f"while kill -0 {os.getpid()} 2>/dev/null; do sleep 0.2; done; "
             f"kill {xvfb.pid}"],
            stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
            start_new_session=True)
    else:
        atexit.register(xvfb.terminate)
    os.environ["DISPLAY"] = ":" + number
    os.environ.setdefault("LIBGL_ALWAYS_SOFTWARE", "1")  # cw::UseSoftwareRendering
    os.environ.setdefault("GALLIUM_DRIVER", "llvmpipe")
    return os.environ["DISPLAY"]
