// Small OBJ models made of axis-aligned boxes for the shape-search tests (issue 22): a model
// is a list of boxes, written as one OBJ file; Seat is a chair-like one.
#ifndef cwSearchTestShapes_h
#define cwSearchTestShapes_h

#include <array>
#include <filesystem>
#include <fstream>
#include <vector>

namespace cwtest
{

using Box = std::array<double, 6>; // x0 y0 z0 x1 y1 z1

/// Writes boxes as one OBJ model (its folder made if needed).
inline void WriteBoxes(const std::filesystem::path& path, const std::vector<Box>& boxes)
{
  std::filesystem::create_directories(path.parent_path());
  std::ofstream out(path);
  int base = 1;
  for (const auto& b : boxes)
  {
    for (int i = 0; i < 8; ++i)
    {
      out << "v " << (i & 1 ? b[3] : b[0]) << " " << (i & 2 ? b[4] : b[1]) << " "
          << (i & 4 ? b[5] : b[2]) << "\n";
    }
    const int quads[6][4] = { { 0, 2, 3, 1 }, { 4, 5, 7, 6 }, { 0, 1, 5, 4 }, { 2, 6, 7, 3 },
      { 0, 4, 6, 2 }, { 1, 3, 7, 5 } };
    for (const auto& q : quads)
    {
      out << "f " << base + q[0] << " " << base + q[1] << " " << base + q[2] << " " << base + q[3]
          << "\n";
    }
    base += 8;
  }
}

/// A seat, a back and one leg.
inline const std::vector<Box> Seat = { { 0, 0, 0, 2, 2, 0.3 }, { 0, 0, 0.3, 2, 0.3, 2.5 },
  { 0, 0, -2, 0.3, 0.3, 0 } };

} // namespace cwtest

#endif
