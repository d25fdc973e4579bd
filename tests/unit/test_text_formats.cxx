#include "cwModelReader.h"
#include "cwTestUtil.h"
// Placeholder: the tests of this file are being written.
TEST(Placeholder, Builds) { EXPECT_EQ(cw::LowerExtension("a.GLB"), ".glb"); }
