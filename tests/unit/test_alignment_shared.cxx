// Optimal alignment on real models: every 19th model of ../shared/data/retrieval-dev (20
// models of many classes) against a randomly turned, scaled, moved, re-tessellated and noised
// copy of itself, mirrored in every other trial. Most real models are mirror-symmetric, so
// success is judged as in `cutaway eval-align`: within 5 degrees of the truth, or fitting at
// least as well as the truth turned by 5 degrees. The SSD aligner must succeed on at least
// 18 of 20 and not fall behind the PCA baseline. Then the same on deformed copies (issue 23).
#include "cwAlignmentEvaluation.h"
#include "cwModelReader.h"
#include "cwShapeIndex.h"
#include "cwShapeSearchModel.h"
#include "cwTestUtil.h"

#include <filesystem>
#include <random>

TEST(AlignmentShared, RandomCopiesOfRetrievalDevModels)
{
  CW_REQUIRE_SHARED(dev, "retrieval-dev/labels.csv");
  const auto root = std::filesystem::path(dev).parent_path();
  const auto rows = cw::ReadShapeLabels(dev);
  std::mt19937 rng(19);
  int trials = 0, ssd = 0, pca = 0;
  for (std::size_t i = 0; i < rows.size(); i += 19)
  {
    const cw::SurfaceMesh mesh =
      cw::SurfaceFromModel(cw::ReadModel((root / rows[i].second).string()));
    const cw::AlignmentTrial r = cw::RunAlignmentTrial(mesh, rng, trials % 2 == 1);
    const bool ssdOk = r.SsdError <= 5.0 || r.Ssd.Distance <= r.Distance5;
    ssd += ssdOk;
    pca += r.PcaError <= 5.0 || r.Pca.Distance <= r.Distance5;
    ++trials;
    std::printf("%-40s SSD %6.1f deg (d %.3g) PCA %6.1f deg (d %.3g) truth d %.3g, 5 deg d %.3g\n",
      rows[i].second.c_str(), r.SsdError, r.Ssd.Distance, r.PcaError, r.Pca.Distance,
      r.TruthDistance, r.Distance5);
  }
  ASSERT_EQ(trials, 20);
  EXPECT_GE(ssd, 18);
  EXPECT_GE(ssd, pca);
  std::printf("SSD %d / %d, PCA %d / %d\n", ssd, trials, pca, trials);
}

TEST(AlignmentShared, DeformedCopiesOfRetrievalDevModels)
{
  // Issue 23's class-member stand-in: every 19th model deformed (anisotropic scale up to
  // +-33% along random axes, a bend, 8% of the surface cut away), then turned, mirrored in
  // every third trial, scaled, moved and noised. Success: within 10 degrees up to a symmetry
  // of the model (AlignmentTrial::SsdSymmetricError). `cutaway eval-align --deform --every 9`
  // measured 97.7% (42 of 43) for SSD, 30% for PCA; these 20 gave SSD 17 (the three misses
  // at 11-12 degrees), PCA 6. The rigid aligner of issue 10 placed 74% of the 43.
  CW_REQUIRE_SHARED(dev, "retrieval-dev/labels.csv");
  const auto root = std::filesystem::path(dev).parent_path();
  const auto rows = cw::ReadShapeLabels(dev);
  std::mt19937 rng(23);
  const cw::ClassMemberDeformation deformation;
  int trials = 0, ssd = 0, pca = 0;
  for (std::size_t i = 0; i < rows.size(); i += 19)
  {
    const cw::SurfaceMesh mesh =
      cw::SurfaceFromModel(cw::ReadModel((root / rows[i].second).string()));
    const cw::AlignmentTrial r =
      cw::RunAlignmentTrial(mesh, rng, trials % 3 == 2, {}, 0.005, 200000, &deformation);
    ssd += r.SsdSymmetricError <= 10.0;
    pca += r.PcaSymmetricError <= 10.0;
    ++trials;
    std::printf("%-40s SSD %6.1f deg (%5.1f up to symmetry) PCA %6.1f deg (%5.1f)\n",
      rows[i].second.c_str(), r.SsdError, r.SsdSymmetricError, r.PcaError, r.PcaSymmetricError);
  }
  ASSERT_EQ(trials, 20);
  EXPECT_GE(ssd, 16);
  EXPECT_GT(ssd, pca);
  std::printf("deformed copies: SSD %d / %d, PCA %d / %d within 10 degrees up to symmetry\n", ssd,
    trials, pca, trials);
}
