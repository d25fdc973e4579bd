// Windows on real parts (shared-data suite, skipped loudly without ../shared/data; issue 24):
// `cutaway rig --window Model_21_lateral_head_gastrocnemius_muscle:auto --camera PL.json` on
// the SPL knee atlas, cut as `cutaway cut --cut PART:0,1` cuts it (the rig's window mapping,
// cw::RigWindowCut), from a posterolateral view. The window must follow the muscle round its
// side:
//  - the automatic erosion keeps it on the surface (a solid muscle, the default offset: a skin,
//    no fold, not a thin shell along the view);
//  - the removed region's normals turn round the muscle's long axis by more than a right angle
//    (the middle 95% of its area; a window from one view sees at most the half turned to it,
//    180 degrees from silhouette to silhouette; measured 98);
//  - the volume is at an even depth: 95% of its two sheets' points lie within 10% of the
//    offset from the offset away from the muscle's surface (sheets along the normals), where
//    the prism along the view (the planar erosion, printed for comparison) thins to nothing
//    toward the silhouette (measured: 39% of its points nearer the surface than 0.9 offsets,
//    the surface window's 0.6%).
#include "cwAutomaticWindow.h"
#include "cwModel.h"
#include "cwModelReader.h"
#include "cwRig.h"
#include "cwRigModel.h"
#include "cwRigWindow.h"
#include "cwSurfaceWindow.h"
#include "cwWindowCut.h"

#include "cwTestUtil.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <vector>

namespace
{
using Eigen::Vector3d;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Triangles = std::vector<Kernel::Triangle_3>;
using Tree = CGAL::AABB_tree<
  CGAL::AABB_traits<Kernel, CGAL::AABB_triangle_primitive<Kernel, Triangles::const_iterator>>>;

/// Shares of the volume's points nearer the surface than (1 - 0.1) and 0.5 of the offset, and
/// farther than 1.1 offsets.
struct Depths
{
  double Shallow = 0, Thin = 0, Deep = 0;
};

Depths VolumeDepths(const Tree& surface, const cw::CuttingVolume& volume, double offset)
{
  Depths d;
  for (const Vector3d& p : volume.Mesh.Points)
  {
    const double distance =
      std::sqrt(surface.squared_distance(Kernel::Point_3(p.x(), p.y(), p.z())));
    d.Shallow += distance < 0.9 * offset;
    d.Thin += distance < 0.5 * offset;
    d.Deep += distance > 1.1 * offset;
  }
  const double n = static_cast<double>(std::max<size_t>(1, volume.Mesh.Points.size()));
  d.Shallow /= n, d.Thin /= n, d.Deep /= n;
  return d;
}
} // namespace

TEST(WindowShared, GastrocnemiusWindowFromBehindFollowsTheMuscleRoundItsSide)
{
  CW_REQUIRE_SHARED(dir, "knee-atlas/Data");
  auto model = cw::ReadModel(dir);
  const std::string name = "Model_21_lateral_head_gastrocnemius_muscle";
  const int index = cw::FindPart(model, name);
  ASSERT_GE(index, 0) << name << " not in " << dir;
  cw::CameraParameters camera; // posterolateral, looking at the lateral head
  camera.Position = { { -176.7, -248.5, 5.0 } };
  camera.FocalPoint = { { -26.7, -48.5, -20.0 } };
  camera.ViewUp = { { 0, 0, 1 } };

  // As `cutaway rig --window PART:auto` writes the mapping.
  const cw::AutomaticWindowResult found = cw::AutomaticWindowCurve(model, index, camera);
  ASSERT_TRUE(found.Ok) << found.Error;
  cw::RigPart part;
  part.Name = name;
  part.Type = cw::PartType::Shell;
  part.HasWindow = true;
  for (const Vector3d& p : found.Curve)
  {
    part.Window.Curve.Points.push_back({ { p.x(), p.y(), p.z() } });
  }
  for (int k = 0; k < 3; ++k)
  {
    part.Window.Direction[k] = camera.Position[k] - camera.FocalPoint[k];
  }
  ASSERT_EQ(part.Window.Erosion, cw::RigWindow::Auto);
  const cw::TriangleMesh shell = cw::ToTriangleMesh(cw::GetPartMesh(model, index));
  const cw::RigWindowCut window(part, shell);
  ASSERT_TRUE(window.IsValid()) << window.Error();
  const cw::FreeformWindow* freeform = window.Freeform();
  ASSERT_NE(freeform, nullptr);
  std::cout << "[ figures  ] gastrocnemius window: " << found.Curve.size()
            << " curve points, surface sheets fold " << freeform->SurfaceFold()
            << ", no deeper than the offset under " << freeform->Through() << "\n";
  ASSERT_EQ(freeform->Mode(), cw::FreeformWindowParameters::Surface);
  const cw::SurfaceWindow* surface = freeform->Surface();
  ASSERT_NE(surface, nullptr);

  // The muscle's long axis (its points' principal axis) and the region's normals round it.
  Vector3d mean = Vector3d::Zero();
  for (const Vector3d& p : shell.Points)
  {
    mean += p / static_cast<double>(shell.Points.size());
  }
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const Vector3d& p : shell.Points)
  {
    covariance += (p - mean) * (p - mean).transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(covariance);
  const Vector3d axis = eigen.eigenvectors().col(2);
  const Vector3d e1 = axis.unitOrthogonal(), e2 = axis.cross(e1);
  const cw::SurfaceRegion region = surface->Region(0.0);
  ASSERT_FALSE(region.Empty());
  std::vector<std::pair<double, double>> turns; // (angle round the axis, area)
  Vector3d meanNormal = Vector3d::Zero();
  for (const auto& t : region.Triangles)
  {
    const Vector3d n =
      (region.Points[t[1]] - region.Points[t[0]]).cross(region.Points[t[2]] - region.Points[t[0]]);
    meanNormal += n - n.dot(axis) * axis;
  }
  const double center = std::atan2(meanNormal.dot(e2), meanNormal.dot(e1));
  double total = 0;
  for (const auto& t : region.Triangles)
  {
    const Vector3d n =
      (region.Points[t[1]] - region.Points[t[0]]).cross(region.Points[t[2]] - region.Points[t[0]]);
    const Vector3d across = n - n.dot(axis) * axis;
    if (!(across.norm() > 0))
    {
      continue;
    }
    const double angle =
      std::remainder(std::atan2(across.dot(e2), across.dot(e1)) - center, 2 * M_PI);
    turns.emplace_back(angle, 0.5 * n.norm());
    total += 0.5 * n.norm();
  }
  std::sort(turns.begin(), turns.end());
  auto quantile = [&](double q)
  {
    double sum = 0;
    for (const auto& [angle, area] : turns)
    {
      sum += area;
      if (sum >= q * total)
      {
        return angle;
      }
    }
    return turns.back().first;
  };
  const double span = (quantile(0.975) - quantile(0.025)) * 180 / M_PI;
  std::cout << "[ figures  ] gastrocnemius window: area " << region.Area() << " mm^2 in "
            << region.Triangles.size() << " triangles; normals turn " << span
            << " degrees round the muscle's axis (middle 95% of the area)\n";
  EXPECT_GT(span, 90.0);

  // The volume at an even depth, on both sides of the surface.
  Triangles triangles;
  for (const auto& t : shell.Triangles)
  {
    const Vector3d &a = shell.Points[t[0]], &b = shell.Points[t[1]], &c = shell.Points[t[2]];
    triangles.emplace_back(Kernel::Point_3(a.x(), a.y(), a.z()),
      Kernel::Point_3(b.x(), b.y(), b.z()), Kernel::Point_3(c.x(), c.y(), c.z()));
  }
  Tree tree(triangles.begin(), triangles.end());
  tree.accelerate_distance_queries();
  const double offset = surface->Offset();
  const cw::CuttingVolume volume = window.Volume(cw::ParameterRange{});
  ASSERT_TRUE(volume.IsValid());
  const Depths even = VolumeDepths(tree, volume, offset);
  // The planar erosion of the same mapping, for comparison.
  cw::RigPart planarPart = part;
  planarPart.Window.Erosion = cw::RigWindow::Planar;
  const cw::RigWindowCut planar(planarPart, shell);
  ASSERT_TRUE(planar.IsValid()) << planar.Error();
  const Depths prism = VolumeDepths(tree, planar.Volume(cw::ParameterRange{}), offset);
  std::cout << "[ figures  ] gastrocnemius window, offset " << offset
            << " mm: volume points nearer the surface than 0.9 / 0.5 offsets, farther than 1.1: "
               "surface "
            << even.Shallow << " / " << even.Thin << ", " << even.Deep << "; planar prism "
            << prism.Shallow << " / " << prism.Thin << ", " << prism.Deep << "\n";
  EXPECT_LT(even.Thin, 0.01);
  EXPECT_LT(even.Shallow, 0.05);
  EXPECT_LT(even.Deep, 0.05);
  EXPECT_GT(prism.Shallow, 0.1); // the criterion tells the two apart
}
