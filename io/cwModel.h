// The Model: a multi-part surface model, the one data structure every reader fills and every
// filter consumes (Li et al. 2007 work on "a model made of parts"; so does modeling by example).
//
// A Model is a plain vtkPartitionedDataSetCollection, so any VTK filter or writer can take it:
//  - part i is partitioned dataset i, holding one triangle vtkPolyData (partition 0);
//  - its name is the metadata key vtkCompositeDataSet::NAME() — unique within the model and
//    stable, it is the identifier rigs, targets and the CLI use;
//  - its colour, when the file had one, is the field-data array "Color" (3 doubles in [0,1])
//    of the polydata, so it survives filters that pass field data;
//  - its display name, when the file had one (an atlas's annotation), is the field-data
//    string array "DisplayName"; cwPartNames.h reads it (PartDisplayName) and looks parts up;
//  - the hierarchy (groups) is the collection's vtkDataAssembly: one node per group and one
//    leaf per part (attribute "label" holds the readable name, since node names must be XML
//    names), the leaf referencing the part's dataset index.
#ifndef cwModel_h
#define cwModel_h

#include "cwio_export.h"

#include <vtkPartitionedDataSetCollection.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <array>
#include <string>
#include <vector>

namespace cw
{

/// One part as a reader hands it over, before validation and naming.
struct CWIO_EXPORT RawPart
{
  std::string Name;                  ///< as in the file; may be empty or repeated
  std::string File;                  ///< the file it came from (set by ReadRawParts)
  std::vector<std::string> Groups;   ///< group path from the root, outermost first
  vtkSmartPointer<vtkPolyData> Mesh; ///< any polygons; validated by CleanPartMesh
  bool HasColor = false;
  std::array<double, 3> Color{ { 0.8, 0.8, 0.8 } };
  /// What labels and reports show (an atlas's annotation, a colour table's name); empty = the
  /// name made readable (cwPartNames.h). Stored as the field array "DisplayName".
  std::string DisplayName;
};

/// Builds a Model from validated parts. Names are made unique deterministically: empty names
/// become "part_<n>" (n = 1-based position), the k-th repeat of a name gets "_<k>" appended
/// (skipping suffixes already taken), in file order. The model shares the parts' meshes (no
/// copy): a part's colour is stored on its mesh as the field array "Color", so the caller's mesh
/// gets it too (an equal colour already there is left alone, keeping the mesh's MTime).
CWIO_EXPORT vtkSmartPointer<vtkPartitionedDataSetCollection> BuildModel(
  const std::vector<RawPart>& parts);

CWIO_EXPORT unsigned int GetNumberOfParts(vtkPartitionedDataSetCollection* model);
CWIO_EXPORT std::string GetPartName(vtkPartitionedDataSetCollection* model, unsigned int i);
CWIO_EXPORT vtkPolyData* GetPartMesh(vtkPartitionedDataSetCollection* model, unsigned int i);
/// False (and rgb untouched) when the part has no colour.
CWIO_EXPORT bool GetPartColor(
  vtkPartitionedDataSetCollection* model, unsigned int i, double rgb[3]);
/// The groups above part i, outermost first (empty for a part at the root).
CWIO_EXPORT std::vector<std::string> GetPartGroups(
  vtkPartitionedDataSetCollection* model, unsigned int i);
/// GetPartGroups of every part, in one walk of the hierarchy (GetPartGroups walks all of it
/// for each part: a model rebuilt per drag frame paid parts x nodes).
CWIO_EXPORT std::vector<std::vector<std::string>> GetAllPartGroups(
  vtkPartitionedDataSetCollection* model);
/// Index of the part with this name, or -1.
CWIO_EXPORT int FindPart(vtkPartitionedDataSetCollection* model, const std::string& name);
/// Total triangles over all parts.
CWIO_EXPORT vtkIdType GetNumberOfTriangles(vtkPartitionedDataSetCollection* model);

/// The deterministic renaming BuildModel applies, exposed for tests and writers.
CWIO_EXPORT std::vector<std::string> MakeUniqueNames(const std::vector<std::string>& names);

/// A valid vtkDataAssembly node name for any string (letters, digits, '_', '-', '.';
/// not starting with a digit, '-', '.' or "xml").
CWIO_EXPORT std::string MakeValidNodeName(const std::string& name);

} // namespace cw

#endif
