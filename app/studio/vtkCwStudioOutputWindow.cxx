#include "vtkCwStudioOutputWindow.h"

#include "qCwStudioWindow.h"

#include <QStatusBar>

#include <vtkObjectFactory.h>

#include <iostream>

vtkStandardNewMacro(vtkCwStudioOutputWindow);

void vtkCwStudioOutputWindow::DisplayText(const char* text)
{
  if (text)
  {
    std::cerr << text;
  }
}

void vtkCwStudioOutputWindow::Forward(const char* text, bool error)
{
  const QString message = QString::fromUtf8(text ? text : "").trimmed();
  std::cerr << message.toStdString() << "\n";
  QPointer<qCwStudioWindow> w = this->Window;
  if (w)
  {
    QMetaObject::invokeMethod(
      w,
      [w, message, error]()
      {
        if (!w)
        {
          return;
        }
        // VTK's text starts with "ERROR: In file, line N\nvtkClass (0x..): what".
        const int cut = message.indexOf("): ");
        const QString what = cut >= 0 ? message.mid(cut + 3) : message;
        if (error)
        {
          w->showVtkError(what);
        }
        else
        {
          w->statusBar()->showMessage(QObject::tr("VTK warning: %1").arg(what), 10000);
        }
      },
      Qt::QueuedConnection);
  }
}
