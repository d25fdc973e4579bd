// `cutaway guide` end to end (issue 21): the guide of the bundled knee sample, its index.html
// checked in a real browser (Debian's chromium, headless: a screenshot of the page compared
// thumbnail by thumbnail with the guide's PNGs, at the places the page states), and a Ctrl-C
// mid-guide that keeps the pages done and a re-run that makes only what is missing. The
// bundled atlas's guide (names, groups, re-runs, determinism) is in test_cli_atlas.cxx.
#include "cwCliRun.h"
#include "cwTestUtil.h"

#include "cwModelRenderer.h"

#include <vtkImageData.h>

#include <nlohmann/json.hpp>

#include <array>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <thread>

#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace
{

using cwtest::RunCutaway;

std::string KneeSample()
{
  return std::string(CUTAWAY_RESOURCES) + "/knee-sample/knee-sample.mrml";
}

nlohmann::json ReadJson(const std::string& path)
{
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

/// The chromium on PATH, or "".
std::string Chromium()
{
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "");
  std::string dir;
  while (std::getline(dirs, dir, ':'))
  {
    for (const char* name : { "chromium", "chromium-browser" })
    {
      const fs::path p = fs::path(dir) / name;
      if (::access(p.c_str(), X_OK) == 0)
      {
        return p.string();
      }
    }
  }
  return "";
}

/// The grid index.html states (cwGuide.h, GuideIndexLayout).
struct Layout
{
  int Left = -1, Top = -1, Columns = 0, CellWidth = 0, CellHeight = 0, ThumbWidth = 0,
      ThumbHeight = 0;
};

Layout ReadLayout(const std::string& html)
{
  Layout g;
  auto attr = [&](const std::string& name)
  {
    std::smatch m;
    const std::regex re("class=\"grid\"[^>]* data-" + name + "=\"([0-9]+)\"");
    return std::regex_search(html, m, re) ? std::stoi(m[1]) : -1;
  };
  g.Left = attr("left");
  g.Top = attr("top");
  g.Columns = attr("columns");
  g.CellWidth = attr("cell-width");
  g.CellHeight = attr("cell-height");
  g.ThumbWidth = attr("thumb-width");
  g.ThumbHeight = attr("thumb-height");
  return g;
}

/// The img sources of the index, in page order.
std::vector<std::string> ImageSources(const std::string& html)
{
  std::vector<std::string> out;
  const std::regex re("<img src=\"([^\"]+)\"");
  for (auto it = std::sregex_iterator(html.begin(), html.end(), re); it != std::sregex_iterator();
       ++it)
  {
    out.push_back((*it)[1]);
  }
  return out;
}

/// RGB of (x, y) counted from the top-left corner, as a browser and a PNG file count.
std::array<int, 3> Pixel(vtkImageData* image, int x, int y)
{
  int dims[3];
  image->GetDimensions(dims);
  const int comps = image->GetNumberOfScalarComponents();
  const auto* p = static_cast<const unsigned char*>(image->GetScalarPointer(x, dims[1] - 1 - y, 0));
  return { p[0], p[comps > 2 ? 1 : 0], p[comps > 2 ? 2 : 0] };
}

/// Mean over the pixels of the largest channel difference of the screenshot's region at
/// (left, top) and the image, and the share of pixels differing by more than 16 levels.
std::pair<double, double> Difference(vtkImageData* shot, int left, int top, vtkImageData* image)
{
  int dims[3];
  image->GetDimensions(dims);
  double sum = 0;
  long far = 0;
  for (int y = 0; y < dims[1]; ++y)
  {
    for (int x = 0; x < dims[0]; ++x)
    {
      const auto a = Pixel(shot, left + x, top + y), b = Pixel(image, x, y);
      int d = 0;
      for (int c = 0; c < 3; ++c)
      {
        d = std::max(d, std::abs(a[c] - b[c]));
      }
      sum += d;
      far += d > 16;
    }
  }
  const double n = double(dims[0]) * dims[1];
  return { sum / n, far / n };
}

/// Block means (a grid of bx x by blocks) of the region (left, top, w, h) of an image: what a
/// thumbnail and the full picture it was scaled from have in common.
std::vector<double> Blocks(vtkImageData* image, int left, int top, int w, int h, int bx, int by)
{
  std::vector<double> out(size_t(bx) * by * 3, 0.0);
  std::vector<double> count(size_t(bx) * by, 0.0);
  for (int y = 0; y < h; ++y)
  {
    for (int x = 0; x < w; ++x)
    {
      const size_t b = size_t(y * by / h) * bx + size_t(x * bx / w);
      const auto p = Pixel(image, left + x, top + y);
      for (int c = 0; c < 3; ++c)
      {
        out[b * 3 + c] += p[c];
      }
      count[b] += 1;
    }
  }
  for (size_t b = 0; b < count.size(); ++b)
  {
    for (int c = 0; c < 3; ++c)
    {
      out[b * 3 + c] /= count[b];
    }
  }
  return out;
}

/// Screenshots page (an absolute path) at w x h CSS pixels with headless chromium; the PNG's
/// path, or "" with the reason in why.
std::string Screenshot(const std::string& chromium, const std::string& page, int w, int h,
  const cwtest::TempDir& dir, const std::string& name, std::string& why)
{
  const std::string shot = dir.File(name + ".png");
  // As root (CI's containers) chromium needs --no-sandbox; a profile of its own; no GPU; no
  // Xvfb in headless mode. A budget of virtual time lets every image decode before the shot.
  const std::string cmd = "timeout 120 '" + chromium +
    "' --headless --no-sandbox --disable-gpu --hide-scrollbars --force-device-scale-factor=1 "
    "--no-first-run --disable-dev-shm-usage --user-data-dir='" +
    dir.File(name + "-profile") + "' --window-size=" + std::to_string(w) + "," + std::to_string(h) +
    " --virtual-time-budget=5000 --screenshot='" + shot + "' 'file://" + page + "' >'" +
    dir.File(name + ".log") + "' 2>&1";
  const int status = std::system(cmd.c_str());
  if (status != 0 || !fs::exists(shot))
  {
    why = "chromium exited " + std::to_string(WEXITSTATUS(status)) + ": " +
      cwtest::ReadText(dir.File(name + ".log"));
    return "";
  }
  return shot;
}

struct ThumbnailCheck
{
  std::string Source;
  double MeanDifference = 0, FarShare = 0; ///< screenshot region vs the thumbnail PNG
  double BlockDifference = 0;              ///< screenshot region vs the full picture, by blocks
  bool Shown() const { return MeanDifference < 2.0 && FarShare < 0.01 && BlockDifference < 12; }
};

/// Each entry's thumbnail in the screenshot (entry k in cell k), compared with its PNG and with
/// the full picture it was made from; slugs: the entries of guide.json, in order.
std::vector<ThumbnailCheck> CheckThumbnails(vtkImageData* shot, const Layout& g,
  const std::vector<std::string>& slugs, const std::string& guide)
{
  std::vector<ThumbnailCheck> out;
  for (size_t k = 0; k < slugs.size(); ++k)
  {
    ThumbnailCheck c;
    const std::string& slug = slugs[k];
    c.Source = "thumbs/" + slug + ".png";
    const int left = g.Left + int(k % g.Columns) * g.CellWidth;
    const int top = g.Top + int(k / g.Columns) * g.CellHeight;
    auto thumb = cw::ReadPng(guide + "/thumbs/" + slug + ".png");
    auto full = cw::ReadPng(guide + "/" + slug + ".png");
    if (!thumb || !full)
    {
      c.MeanDifference = 255;
      out.push_back(c);
      continue;
    }
    std::tie(c.MeanDifference, c.FarShare) = Difference(shot, left, top, thumb);
    int fd[3];
    full->GetDimensions(fd);
    const auto a = Blocks(shot, left, top, g.ThumbWidth, g.ThumbHeight, 16, 12);
    const auto b = Blocks(full, 0, 0, fd[0], fd[1], 16, 12);
    for (size_t i = 0; i < a.size(); ++i)
    {
      c.BlockDifference = std::max(c.BlockDifference, std::abs(a[i] - b[i]));
    }
    out.push_back(c);
  }
  return out;
}

} // namespace

// The "Done when": the knee sample's guide has 18 pages and an index whose every
// thumbnail a real browser shows where the page says it is. The same check on a copy of the
// page with one broken img src must find that thumbnail missing (the test can fail).
TEST(GuideCli, KneeSampleGuideShowsEveryThumbnailInChromium)
{
#if defined(__SANITIZE_ADDRESS__)
  // The sanitizer stage would spend minutes making 18 exact cutaways unoptimized to re-check a
  // browser's layout; the Release stage runs it, and the guide's code is sanitized by the
  // other guide tests.
  GTEST_SKIP() << "SKIPPED: the browser check runs in the Release build, not under the sanitizers";
#endif
  cwtest::TempDir dir;
  const std::string out = fs::absolute(dir.File("guide")).string();
  const auto start = std::chrono::steady_clock::now();
  const auto r = RunCutaway("guide '" + KneeSample() + "' --all -o '" + out + "'");
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  RecordProperty("guide_seconds", std::to_string(seconds));
  ASSERT_EQ(r.Code, 0) << r.Err;
  EXPECT_NE(r.Out.find("18 entries (18 made, 0 unchanged)"), std::string::npos) << r.Out;
  size_t pages = 0;
  for (const auto& f : fs::directory_iterator(out))
  {
    pages += f.path().extension() == ".html" && f.path().filename() != "index.html";
  }
  EXPECT_EQ(pages, 18u);
  const std::string html = cwtest::ReadText(out + "/index.html");
  const Layout g = ReadLayout(html);
  ASSERT_GT(g.Columns, 0) << "index.html states no grid";
  EXPECT_EQ(g.ThumbWidth, 320);
  EXPECT_EQ(g.ThumbHeight, 240);
  // The entries in guide.json's order, each with its thumbnail in the page, in that order.
  std::vector<std::string> slugs;
  const nlohmann::json guide = ReadJson(out + "/guide.json");
  for (const auto& e : guide["entries"])
  {
    slugs.push_back(e["slug"]);
  }
  ASSERT_EQ(slugs.size(), 18u);
  const std::vector<std::string> sources = ImageSources(html);
  ASSERT_EQ(sources.size(), 18u);
  for (size_t k = 0; k < slugs.size(); ++k)
  {
    EXPECT_EQ(sources[k], "thumbs/" + slugs[k] + ".png");
  }

  const std::string chromium = Chromium();
  if (chromium.empty())
  {
    GTEST_SKIP() << "SKIPPED: no chromium on PATH (`./dev deps` installs it); the index was not "
                    "checked in a browser";
  }
  const int rows = int((sources.size() + g.Columns - 1) / g.Columns);
  const int w = 2 * g.Left + g.Columns * g.CellWidth, h = g.Top + rows * g.CellHeight;
  std::string why;
  const std::string shot = Screenshot(chromium, out + "/index.html", w, h, dir, "index", why);
  ASSERT_FALSE(shot.empty()) << why;
  auto image = cw::ReadPng(shot);
  ASSERT_TRUE(image);
  int dims[3];
  image->GetDimensions(dims);
  ASSERT_EQ(dims[0], w);
  ASSERT_EQ(dims[1], h);
  double worstMean = 0, worstBlock = 0;
  for (const ThumbnailCheck& c : CheckThumbnails(image, g, slugs, out))
  {
    worstMean = std::max(worstMean, c.MeanDifference);
    worstBlock = std::max(worstBlock, c.BlockDifference);
    EXPECT_TRUE(c.Shown()) << c.Source << ": mean difference " << c.MeanDifference
                           << ", pixels off by > 16: " << c.FarShare
                           << ", largest block difference from the picture " << c.BlockDifference
                           << " (screenshot: " << shot << ")";
  }

  RecordProperty("worst_mean_difference", std::to_string(worstMean));
  RecordProperty("worst_block_difference", std::to_string(worstBlock));

  // A page with a broken thumbnail: the check sees it, and only it.
  const std::string broken = out + "/broken.html";
  cwtest::WriteText(broken,
    std::regex_replace(html, std::regex("<img src=\"" + sources[5] + "\""),
      "<img src=\"thumbs/missing.png\"", std::regex_constants::format_first_only));
  const std::string bad = Screenshot(chromium, broken, w, h, dir, "broken", why);
  ASSERT_FALSE(bad.empty()) << why;
  auto badImage = cw::ReadPng(bad);
  ASSERT_TRUE(badImage);
  const auto checks = CheckThumbnails(badImage, g, slugs, out);
  for (size_t k = 0; k < checks.size(); ++k)
  {
    EXPECT_EQ(checks[k].Shown(), k != 5) << checks[k].Source << ": " << checks[k].MeanDifference;
    if (k == 5)
    {
      RecordProperty("broken_mean_difference", std::to_string(checks[k].MeanDifference));
    }
  }
}

// Ctrl-C mid-guide: exit 130, the entries done stay whole (picture, thumbnail, page, in the
// index and guide.json), nothing half-written; the same command again makes only the rest.
TEST(GuideCli, SigintKeepsThePagesDoneAndTheRerunMakesOnlyTheRest)
{
  cwtest::TempDir dir;
  const std::string out = dir.File("guide");
  const std::string err = dir.File("err.txt");
  const std::string size = "320x240";
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0)
  {
    std::freopen("/dev/null", "w", stdout);
    std::freopen(err.c_str(), "w", stderr);
    ::execl(CUTAWAY_EXE, CUTAWAY_EXE, "guide", KneeSample().c_str(), "--target", "tibia",
      "--target", "fibula", "--target", "patella", "--target", "patellar ligament", "--target",
      "popliteal artery", "--target", "anterior cruciate ligament", "--size", size.c_str(), "-o",
      out.c_str(), (char*)nullptr);
    ::_exit(127);
  }
  // Interrupt once two entries are done (the progress line of the second).
  const auto start = std::chrono::steady_clock::now();
  bool seen = false;
  while (!seen && std::chrono::steady_clock::now() - start < std::chrono::seconds(120))
  {
    seen = cwtest::ReadText(err).find("[2/6]") != std::string::npos;
    if (!seen)
    {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }
  ::kill(pid, SIGINT);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(seen) << cwtest::ReadText(err);
  ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << WTERMSIG(status);
  ASSERT_EQ(WEXITSTATUS(status), 130) << cwtest::ReadText(err);

  const auto guide = ReadJson(out + "/guide.json");
  const size_t done = guide["entries"].size();
  EXPECT_GE(done, 2u);
  EXPECT_LT(done, 6u);
  const std::string index = cwtest::ReadText(out + "/index.html");
  EXPECT_EQ(ImageSources(index).size(), done);
  std::set<std::string> expected = { "guide.json", "index.html" };
  for (const auto& e : guide["entries"])
  {
    const std::string slug = e["slug"];
    for (const std::string f : { slug + ".png", slug + ".html", "thumbs/" + slug + ".png" })
    {
      EXPECT_TRUE(fs::exists(out + "/" + f)) << f;
      expected.insert(f);
    }
    EXPECT_NE(index.find("<img src=\"thumbs/" + slug + ".png\""), std::string::npos) << slug;
  }
  // Nothing else: no picture of the entry that was cut short, no temporary file.
  for (const auto& f : fs::recursive_directory_iterator(out))
  {
    if (f.is_regular_file())
    {
      EXPECT_TRUE(expected.count(fs::relative(f.path(), out).string()))
        << "left over: " << f.path();
    }
  }

  const auto again = RunCutaway("guide '" + KneeSample() +
    "' --target tibia --target fibula --target patella --target 'patellar ligament' --target "
    "'popliteal artery' --target 'anterior cruciate ligament' --size " +
    size + " -o '" + out + "'");
  ASSERT_EQ(again.Code, 0) << again.Err;
  EXPECT_NE(again.Out.find("6 entries (" + std::to_string(6 - done) + " made, " +
              std::to_string(done) + " unchanged)"),
    std::string::npos)
    << again.Out;
  EXPECT_EQ(ReadJson(out + "/guide.json")["entries"].size(), 6u);
}
