// Readable names and name lookup (issue 21): a part's display name (what labels, reports,
// the studio and search results show) beside its stable identifier (the unique
// vtkCompositeDataSet::NAME() that rigs, targets and the CLI use, unchanged), and the one
// lookup every front end uses to turn what a user typed into parts or groups.
//
// The display name is the Open Anatomy atlas's annotation or the Slicer colour table's name
// when the file had one (the polydata's field array "DisplayName", one string, so it survives
// filters that pass field data, as "Color" does), else the identifier made readable
// (ReadablePartName).
#ifndef cwPartNames_h
#define cwPartNames_h

#include "cwio_export.h"

#include <vtkPartitionedDataSetCollection.h>

#include <string>
#include <vector>

namespace cw
{

/// "Model_31_anterior_cruciate_ligament" -> "anterior cruciate ligament": drops a file
/// extension, the Slicer atlas prefix "Model_<n>_", BodyParts3D's "FJ<n>_BP<n>_FMA<n>_" ids
/// ("FJ806_BP62274_FMA9710_Vomer" -> "Vomer") and a bare numeric prefix, turns '_' into
/// spaces, splits camelCase, collapses blanks. Returns the name unchanged when nothing is left.
CWIO_EXPORT std::string ReadablePartName(const std::string& name);

/// Part i's display name: its "DisplayName" field array when set, else
/// ReadablePartName(GetPartName(model, i)). "" for an index out of range.
CWIO_EXPORT std::string PartDisplayName(vtkPartitionedDataSetCollection* model, unsigned int i);

/// s in lower case (ASCII), for the case-insensitive name look-ups of atlases and the CLI.
CWIO_EXPORT std::string LowerCase(std::string s);

/// The "DisplayName" field array BuildModel stores (exposed for writers that copy parts).
CWIO_EXPORT std::string GetStoredDisplayName(
  vtkPartitionedDataSetCollection* model, unsigned int i);

/// The parts a user's query names: the part whose identifier is exactly the query, else every
/// part whose display name equals it ignoring case (several: the query is ambiguous), in part
/// order. Empty: no such part.
CWIO_EXPORT std::vector<int> FindParts(
  vtkPartitionedDataSetCollection* model, const std::string& query);

/// The assembly nodes of the groups labelled name (exactly, else ignoring case), depth first.
CWIO_EXPORT std::vector<int> FindGroups(
  vtkPartitionedDataSetCollection* model, const std::string& name);

/// Every part in a group node, nested groups included, sorted and without repeats.
CWIO_EXPORT std::vector<int> GroupParts(vtkPartitionedDataSetCollection* model, int node);

/// "Vascular System/Arteries": the labels from the outermost group down to node.
CWIO_EXPORT std::string GroupPath(vtkPartitionedDataSetCollection* model, int node);

/// The labels of every group, depth first (for messages that list what exists).
CWIO_EXPORT std::vector<std::string> GroupLabels(vtkPartitionedDataSetCollection* model);

} // namespace cw

#endif
