// Fast generalized winding numbers (Barill et al. 2018, "Fast winding numbers for soups and
// clouds"): a bounding-volume hierarchy over the part's triangles whose far nodes are replaced
// by their first-order (dipole) term. The interactive cut (cwInteractiveCut.h) asks it
// whether a cap triangle lies inside a part that may be open (Li et al. 2007, section 5.1:
// caps only inside the part); it is built once per part and reused while a cut is dragged.
// VTK-free.
#ifndef cwFastWindingNumber_h
#define cwFastWindingNumber_h

#include "cwRiggingMesh.h"
#include "cwcutting_export.h"

#include <Eigen/Core>

#include <vector>

namespace cw
{

class CWCUTTING_EXPORT FastWindingNumber
{
public:
  /// Builds the hierarchy (O(n log n)). mesh is copied; orientation as given.
  explicit FastWindingNumber(const TriangleMesh& mesh);

  /// Winding number at q: 1 inside and 0 outside a closed, outward-oriented mesh. A node is
  /// replaced by its dipole where q is farther than Accuracy times the node's radius.
  double operator()(const Eigen::Vector3d& q) const;

  /// Triangles whose bounding boxes overlap [lo, hi] (appended to out).
  void Overlapping(
    const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, std::vector<int>& out) const;

  /// Far-field criterion (beta in Barill et al.). Dimensionless; default 3; range [1, inf).
  double Accuracy = 3.0;

  const TriangleMesh& Mesh() const { return this->Triangles; }

private:
  struct Node
  {
    Eigen::Vector3d Lo, Hi;     ///< bounding box of the node's triangles
    Eigen::Vector3d Center;     ///< area-weighted centroid
    Eigen::Vector3d AreaNormal; ///< sum of area-weighted normals
    double Radius = 0.0;        ///< farthest vertex from Center
    int Begin = 0, End = 0;     ///< triangle range (into Order) of a leaf
    int Left = -1, Right = -1;  ///< children; -1 for a leaf
  };
  int Build(int begin, int end, std::vector<Eigen::Vector3d>& centroids);
  double Exact(int triangle, const Eigen::Vector3d& q) const;

  TriangleMesh Triangles;
  std::vector<int> Order;
  std::vector<Node> Nodes;
};

} // namespace cw

#endif
