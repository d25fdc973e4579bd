// VTK's messages in Cutaway Studio's window, not only on stderr: errors as the window's error
// dialog (qCwStudioWindow::showVtkError), warnings in its status bar. VTK may report from any
// thread, so the text travels to the window by a queued call; a window that is gone gets
// nothing. qCwStudioWindow installs one (vtkOutputWindow::SetInstance) and removes it.
#ifndef vtkCwStudioOutputWindow_h
#define vtkCwStudioOutputWindow_h

#include <QPointer>

#include <vtkOutputWindow.h>

class qCwStudioWindow;

class vtkCwStudioOutputWindow : public vtkOutputWindow
{
public:
  static vtkCwStudioOutputWindow* New();
  vtkTypeMacro(vtkCwStudioOutputWindow, vtkOutputWindow);
  QPointer<qCwStudioWindow> Window;

  void DisplayText(const char* text) override;
  void DisplayErrorText(const char* text) override { this->Forward(text, true); }
  void DisplayWarningText(const char* text) override { this->Forward(text, false); }
  void DisplayGenericWarningText(const char* text) override { this->Forward(text, false); }

private:
  void Forward(const char* text, bool error);
};

#endif
