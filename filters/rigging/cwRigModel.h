// Rigging a whole Model (Li et al. 2007, section 6: "the system automatically constructs the
// appropriate mapping for every part in the dataset"): the VTK side of the rigging kernels —
// part meshes to TriangleMesh, ComputePartRigging per part, user types applied — giving a cw::Rig
// ready for cw::WriteRig. Used by `cutaway rig` and, later, the studio's controller.
#ifndef cwRigModel_h
#define cwRigModel_h

#include "cwPartRigging.h"
#include "cwResourceLimits.h"
#include "cwRig.h"
#include "cwrigging_export.h"

#include <vtkPartitionedDataSetCollection.h>
#include <vtkPolyData.h>

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace cw
{

struct CWRIGGING_EXPORT RigModelOptions
{
  PartRiggingParameters Parts;
  /// User-chosen types by part name (the section 6 override); these parts get auto = false.
  std::map<std::string, PartType> Types;
  /// Called after each part with (parts done, parts in all); optional.
  std::function<void(unsigned int, unsigned int)> Progress;
  /// Polled before each part; when set, RigModel throws cw::Cancelled. Null: GlobalCancel().
  const CancelFlag* Cancel = nullptr;
};

/// The triangles of a polydata (polygons fan-triangulated, strips split) as a TriangleMesh.
CWRIGGING_EXPORT TriangleMesh ToTriangleMesh(vtkPolyData* mesh);

/// Rigs every part. modelName is stored as the rig's "model". Throws std::invalid_argument
/// when options.Types names a part the model does not have. details (optional) receives the
/// full per-part results (measures, curves) in part order.
CWRIGGING_EXPORT Rig RigModel(vtkPartitionedDataSetCollection* model, const std::string& modelName,
  const RigModelOptions& options = {}, std::vector<PartRigging>* details = nullptr);

} // namespace cw

#endif
