// Synthesized mouse moves for the studio's GUI tests. QTest::mouseMove on a QWidget in Qt 5
// moves the real cursor (QCursor::setPos) and lets the X server deliver the motion: on a busy
// machine the motion can arrive after the release, so a drag became a click (a flaky test
// under CI load). Sending the QMouseEvent directly is synchronous and deterministic.
#ifndef cwGuiTestEvents_h
#define cwGuiTestEvents_h

#include <QApplication>
#include <QMouseEvent>
#include <QWidget>

namespace cwtest
{
/// A mouse move to pos (widget coordinates) with buttons held.
inline void MoveMouse(
  QWidget* widget, QPoint pos, Qt::MouseButtons held, Qt::KeyboardModifiers mods = Qt::NoModifier)
{
  QMouseEvent move(
    QEvent::MouseMove, QPointF(pos), QPointF(widget->mapToGlobal(pos)), Qt::NoButton, held, mods);
  QApplication::sendEvent(widget, &move);
}
} // namespace cwtest

#endif
