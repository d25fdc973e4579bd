// What a front end hands the engine from a user (issue 19): part and group names as typed, and
// the error for a request that cannot be read. The CLI (app/cutaway), the studio and the study
// guide read names through these, so a name means the same part everywhere. (The namespace
// cwcli is historic: the engine's front-end-facing API grew in the CLI.)
#ifndef cwRequest_h
#define cwRequest_h

#include <vtkPartitionedDataSetCollection.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace cwcli
{

/// A request the engine cannot read: bad arguments found after parsing (a malformed --size, an
/// ambiguous part name, ...). The CLI exits 2 on it (README.md).
struct UsageError : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

/// What a user typed for a part, as the part's identifier (cw::FindParts, issue 21): the
/// query itself when it is an identifier or names nothing (the caller reports an unknown part
/// as it always has), else the one part whose display name it is, ignoring case. A display name
/// several parts share is a UsageError listing them, naming the option.
std::string PartIdentifier(
  vtkPartitionedDataSetCollection* model, const std::string& query, const std::string& option);

/// The identifiers of every part of the named groups (nested groups included; cw::FindGroups),
/// appended to parts when not there yet. An unknown group is a cw::InputError listing the
/// model's groups (CLI exit 3); a name several groups share, a UsageError listing their paths.
void AddGroupParts(vtkPartitionedDataSetCollection* model, const std::string& modelPath,
  const std::vector<std::string>& groups, std::vector<std::string>& parts);

} // namespace cwcli

#endif
