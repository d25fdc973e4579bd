/**
 * @class vtkCwVersion
 * @brief The version of Cutaway the module was built from (the project's VERSION), so that
 * Python code can check it: cutaway.vtkCwVersion.GetVersion() (also cutaway.__version__).
 */
#ifndef vtkCwVersion_h
#define vtkCwVersion_h

#include "cutawayFiltersModule.h"

#include <vtkObject.h>

class CUTAWAYFILTERS_EXPORT vtkCwVersion : public vtkObject
{
public:
  static vtkCwVersion* New();
  vtkTypeMacro(vtkCwVersion, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** "MAJOR.MINOR.PATCH". */
  static const char* GetVersion();

protected:
  vtkCwVersion() = default;
  ~vtkCwVersion() override = default;

private:
  vtkCwVersion(const vtkCwVersion&) = delete;
  void operator=(const vtkCwVersion&) = delete;
};

#endif
