// Helpers shared by the tests: temporary folders, writing test files, synthetic shapes.
#ifndef cwTestUtil_h
#define cwTestUtil_h

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

namespace cwtest
{

/// A fresh, empty folder under the build tree, removed at destruction.
class TempDir
{
public:
  TempDir()
  {
    std::random_device rd;
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = info ? std::string(info->test_suite_name()) + "." + info->name() : "tmp";
    this->Path =
      std::filesystem::path(CUTAWAY_BINARY_DIR) / "test-tmp" / (name + "-" + std::to_string(rd()));
    std::filesystem::create_directories(this->Path);
  }
  ~TempDir()
  {
    std::error_code ec;
    std::filesystem::remove_all(this->Path, ec);
  }
  std::string File(const std::string& name) const { return (this->Path / name).string(); }
  std::filesystem::path Path;
};

inline std::string WriteText(const std::string& path, const std::string& text)
{
  std::ofstream out(path, std::ios::binary);
  out << text;
  return path;
}

inline std::string ReadText(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

/// Path of a file in ../shared/data, or "" (and the caller skips loudly) when it is absent.
inline std::string SharedData(const std::string& rel)
{
  std::filesystem::path p = std::filesystem::path(CUTAWAY_SHARED_DATA) / rel;
  std::error_code ec;
  return std::filesystem::exists(p, ec) ? p.string() : std::string();
}

} // namespace cwtest

/// Skips the current test, loudly, in the sanitizer build (CI's `./dev asan` stage): for an
/// end-to-end test that re-checks a picture or a figure of a path another test already runs
/// under the sanitizers, at minutes per run unoptimized (CI's time budget). The Release stage
/// runs it. Say in `why` which test sanitizes the same path.
#if defined(__SANITIZE_ADDRESS__)
#define CW_SKIP_UNDER_SANITIZERS(why)                                                              \
  GTEST_SKIP() << "SKIPPED under the sanitizers (the Release stage runs it): " << (why)
#else
#define CW_SKIP_UNDER_SANITIZERS(why) static_cast<void>(0)
#endif

/// Skips the current test, loudly, when a file of ../shared/data is absent.
#define CW_REQUIRE_SHARED(var, rel)                                                                \
  const std::string var = cwtest::SharedData(rel);                                                 \
  if (var.empty())                                                                                 \
  {                                                                                                \
    GTEST_SKIP() << "SKIPPED: ../shared/data/" << (rel) << " is absent (shared-data suite)";       \
  }

#endif
