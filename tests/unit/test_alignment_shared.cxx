// Optimal alignment on real models: every 19th model of ../shared/data/retrieval-dev (20
// models of many classes) against a randomly turned, scaled, moved, re-tessellated and noised
// copy of itself, mirrored in every other trial. Most real models are mirror-symmetric, so
// success is judged as in `cutaway eval-align`: within 5 degrees of the truth, or fitting at
// least as well as the truth turned by 5 degrees. The SSD aligner must succeed on at least
// 18 of 20 and not fall behind the PCA baseline.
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
