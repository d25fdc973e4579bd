// cwcli::PartIdentifier (cwCli.h): in the guide library (cwguide) with the picture options
// that use it, so the studio's study guide reads part names as the CLI does.
#include "cwCli.h"

#include "cwPartNames.h"

namespace cwcli
{

std::string PartIdentifier(
  vtkPartitionedDataSetCollection* model, const std::string& query, const std::string& option)
{
  const std::vector<int> found = cw::FindParts(model, query);
  if (found.size() == 1)
  {
    return cw::GetPartName(model, found[0]);
  }
  if (found.empty())
  {
    return query;
  }
  std::string list;
  for (int i : found)
  {
    list += (list.empty() ? "" : ", ") + cw::GetPartName(model, i) + " ('" +
      cw::PartDisplayName(model, i) + "')";
  }
  throw UsageError(option + " '" + query + "' is ambiguous: " + std::to_string(found.size()) +
    " parts have that name: " + list + "; give one of their identifiers");
}

} // namespace cwcli
