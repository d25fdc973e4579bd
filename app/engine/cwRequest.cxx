#include "cwRequest.h"

#include "cwInputError.h"
#include "cwModel.h"
#include "cwPartNames.h"

#include <algorithm>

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

void AddGroupParts(vtkPartitionedDataSetCollection* model, const std::string& modelPath,
  const std::vector<std::string>& groups, std::vector<std::string>& parts)
{
  for (const std::string& group : groups)
  {
    const std::vector<int> nodes = cw::FindGroups(model, group);
    if (nodes.empty())
    {
      std::string known;
      for (const std::string& g : cw::GroupLabels(model))
      {
        known += (known.empty() ? "" : ", ") + g;
      }
      throw cw::InputError(modelPath, "",
        "no group named '" + group + "' (" +
          (known.empty() ? std::string("the model has no groups") : "groups: " + known) + ")");
    }
    if (nodes.size() > 1)
    {
      std::string list;
      for (int node : nodes)
      {
        list += (list.empty() ? "" : ", ") + cw::GroupPath(model, node);
      }
      throw UsageError("--target-group '" + group + "' is ambiguous: " + list);
    }
    const std::vector<int> members = cw::GroupParts(model, nodes[0]);
    if (members.empty())
    {
      throw cw::InputError(modelPath, "", "group '" + group + "' holds no part");
    }
    for (int i : members)
    {
      const std::string name = cw::GetPartName(model, i);
      if (std::find(parts.begin(), parts.end(), name) == parts.end())
      {
        parts.push_back(name);
      }
    }
  }
}

} // namespace cwcli
