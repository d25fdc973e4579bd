// The fragment measurement against the GPU one on the real knee atlas (47 parts, 2.1M
// triangles, ../shared/data): the same layers and edges from two views at 512x512.
#include "cwDisplay.h"
#include "cwFragmentAgreement.h"
#include "cwModelReader.h"
#include "cwTestUtil.h"

TEST(FragmentAgreementShared, KneeAtlas)
{
  CW_REQUIRE_SHARED(path, "knee-atlas/KneeAtlas-2015Sept-Slicer4-4Version.mrml");
  auto model = cw::ReadModel(path);
  cwtest::ExpectAgreement(model, cwtest::Orbit(model, 35, 25), 512, 512, "knee atlas, 35/25");
  cwtest::ExpectAgreement(model, cwtest::Orbit(model, 200, -20), 512, 512, "knee atlas, 200/-20");
}

int main(int argc, char** argv)
{
  ::testing::InitGoogleTest(&argc, argv);
  if (!::testing::GTEST_FLAG(list_tests))
  {
    const std::string why = cw::EnsureDisplay();
    if (!why.empty())
    {
      std::fprintf(stderr, "test_fragment_agreement_shared: %s\n", why.c_str());
      return 1;
    }
    cw::UseSoftwareRendering();
  }
  return RUN_ALL_TESTS();
}
