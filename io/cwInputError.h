// Errors and warnings raised while reading a model file.
//
// Every problem with an input names the file, the part (when there is one) and what is
// wrong, so that a user can find and fix it. The CLI maps InputError to exit code 3.
#ifndef cwInputError_h
#define cwInputError_h

#include "cwio_export.h"

#include <stdexcept>
#include <string>
#include <vector>

namespace cw
{

/// A file that cannot be read as a model: unreadable, malformed, or holding invalid geometry.
class CWIO_EXPORT InputError : public std::runtime_error
{
public:
  InputError(std::string file, std::string part, std::string problem);

  const std::string& File() const { return this->File_; }
  const std::string& Part() const { return this->Part_; }
  const std::string& Problem() const { return this->Problem_; }

private:
  std::string File_;
  std::string Part_;
  std::string Problem_;
};

/// "FILE: part 'PART': PROBLEM" (the part is left out when empty).
CWIO_EXPORT std::string FormatProblem(
  const std::string& file, const std::string& part, const std::string& problem);

/// Non-fatal findings of a read (skipped files, removed degenerate triangles, ...).
struct CWIO_EXPORT Diagnostics
{
  std::vector<std::string> Warnings;

  void Warn(const std::string& file, const std::string& part, const std::string& problem)
  {
    this->Warnings.push_back(FormatProblem(file, part, problem));
  }
};

} // namespace cw

#endif
