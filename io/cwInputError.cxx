#include "cwInputError.h"

namespace cw
{

std::string FormatProblem(
  const std::string& file, const std::string& part, const std::string& problem)
{
  std::string s = file;
  if (!part.empty())
  {
    s += ": part '" + part + "'";
  }
  return s + ": " + problem;
}

InputError::InputError(std::string file, std::string part, std::string problem)
  : std::runtime_error(FormatProblem(file, part, problem))
  , File_(std::move(file))
  , Part_(std::move(part))
  , Problem_(std::move(problem))
{
}

} // namespace cw
