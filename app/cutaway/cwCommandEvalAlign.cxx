// `cutaway eval-align DIR [--labels labels.csv] [--trials N] [--seed S] [--bandwidth B]
//  [--limit N] [--json]`: the random-copy alignment trial (cwAlignmentEvaluation.h) for every
// model under DIR (or every row of the labels file): the model against a randomly turned,
// scaled, moved, re-tessellated and noised copy of itself, mirrored in every other trial,
// aligned by the optimal SSD method (section 6.1) and by the PCA baseline (section 8.3).
// Prints the share of trials within 5 and 10 degrees for each, and the share that fit like
// the truth turned by 5 (10) degrees or better (SSD distance at most that of the truth turned
// by that angle, within the angle counting too): a model with a symmetry (most are
// mirror-symmetric) has several equally good placements, of which the angle counts only one.
#include "cwCli.h"

#include "cwAlignmentEvaluation.h"
#include "cwModelReader.h"
#include "cwShapeIndex.h"
#include "cwShapeSearchModel.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <random>

namespace cwcli
{

Command RegisterEvalAlign(CLI::App& app)
{
  struct Args
  {
    std::string Directory, Labels;
    int Trials = 1, Bandwidth = 16, Limit = 0, Candidates = 6;
    unsigned Seed = 2004;
    bool Json = false;
  };
  auto a = std::make_shared<Args>();
  CLI::App* sub = app.add_subcommand(
    "eval-align", "Random-copy alignment trial over a folder of models: SSD vs PCA");
  sub->add_option("DIR", a->Directory, "Folder of models (searched recursively)")
    ->required()
    ->check(CLI::ExistingDirectory);
  sub->add_option("--labels", a->Labels, "CSV class,relpath: only these models")
    ->check(CLI::ExistingFile);
  sub->add_option("--trials", a->Trials, "Trials per model")
    ->capture_default_str()
    ->check(CLI::Range(1, 1000));
  sub->add_option("--seed", a->Seed, "Random seed")->capture_default_str();
  sub->add_option("--bandwidth", a->Bandwidth, "SO(3) bandwidth B")
    ->capture_default_str()
    ->check(CLI::Range(4, 32));
  sub->add_option("--candidates", a->Candidates, "Correlation minima refined")
    ->capture_default_str()
    ->check(CLI::Range(1, 64));
  sub->add_option("--limit", a->Limit, "At most this many models (0: all)")
    ->capture_default_str()
    ->check(CLI::Range(0, 10000000));
  sub->add_flag("--json", a->Json, "Print JSON (with one row per trial)");

  return { sub,
    [a]()
    {
      namespace fs = std::filesystem;
      std::vector<std::string> files;
      if (!a->Labels.empty())
      {
        try
        {
          for (const auto& [cls, rel] : cw::ReadShapeLabels(a->Labels))
          {
            files.push_back(rel);
          }
        }
        catch (const std::runtime_error& e)
        {
          throw cw::InputError(a->Labels, "", e.what());
        }
      }
      else
      {
        std::error_code ec;
        for (auto it = fs::recursive_directory_iterator(
               a->Directory, fs::directory_options::skip_permission_denied, ec);
             it != fs::recursive_directory_iterator(); it.increment(ec))
        {
          if (ec)
          {
            break;
          }
          if (it->is_regular_file(ec) && cw::IsMeshExtension(cw::LowerExtension(it->path())))
          {
            files.push_back(fs::relative(it->path(), a->Directory).generic_string());
          }
        }
        std::sort(files.begin(), files.end());
      }
      if (a->Limit > 0 && files.size() > static_cast<std::size_t>(a->Limit))
      {
        files.resize(a->Limit);
      }
      if (files.empty())
      {
        throw cw::InputError(a->Directory, "", "no model files to evaluate");
      }
      cw::AlignmentParameters p;
      p.Bandwidth = a->Bandwidth;
      p.Candidates = a->Candidates;
      std::mt19937 rng(a->Seed);
      int trials = 0, ssd5 = 0, ssd10 = 0, pca5 = 0, pca10 = 0, count = 0;
      int ssdFit5 = 0, ssdFit10 = 0, pcaFit5 = 0, pcaFit10 = 0;
      double ssdSeconds = 0.0, pcaSeconds = 0.0;
      nlohmann::ordered_json rows = nlohmann::ordered_json::array();
      nlohmann::ordered_json failed = nlohmann::ordered_json::array();
      const auto start = std::chrono::steady_clock::now();
      for (const std::string& rel : files)
      {
        const std::string path = (fs::path(a->Directory) / rel).string();
        cw::SurfaceMesh mesh;
        try
        {
          cw::Diagnostics diag;
          auto model = LoadModel(path, diag, true);
          mesh = cw::SurfaceFromModel(model);
          if (mesh.Triangles.empty())
          {
            throw cw::InputError(path, "", "no polygons");
          }
        }
        catch (const std::exception& e)
        {
          failed.push_back({ { "model", rel }, { "error", e.what() } });
          continue;
        }
        for (int t = 0; t < a->Trials; ++t)
        {
          const bool mirror = (count++ % 2) == 1;
          cw::AlignmentTrial r;
          try
          {
            r = cw::RunAlignmentTrial(mesh, rng, mirror, p);
          }
          catch (const std::exception& e)
          {
            failed.push_back({ { "model", rel }, { "error", e.what() } });
            break;
          }
          ++trials;
          ssd5 += r.SsdError <= 5.0;
          ssd10 += r.SsdError <= 10.0;
          pca5 += r.PcaError <= 5.0;
          pca10 += r.PcaError <= 10.0;
          // Within the angle, or fitting at least as well as the truth turned by it.
          ssdFit5 += r.SsdError <= 5.0 || r.Ssd.Distance <= r.Distance5;
          ssdFit10 += r.SsdError <= 10.0 || r.Ssd.Distance <= r.Distance10;
          pcaFit5 += r.PcaError <= 5.0 || r.Pca.Distance <= r.Distance5;
          pcaFit10 += r.PcaError <= 10.0 || r.Pca.Distance <= r.Distance10;
          ssdSeconds += r.SsdSeconds;
          pcaSeconds += r.PcaSeconds;
          rows.push_back({ { "model", rel }, { "mirror", mirror },
            { "ssd_error_degrees", r.SsdError }, { "pca_error_degrees", r.PcaError },
            { "ssd_distance", r.Ssd.Distance }, { "pca_distance", r.Pca.Distance },
            { "truth_distance", r.TruthDistance }, { "distance_5", r.Distance5 },
            { "distance_10", r.Distance10 }, { "ssd_seconds", r.SsdSeconds } });
        }
        if (!a->Json && trials > 0 && trials % 25 == 0)
        {
          std::fprintf(stderr, "  %d trials: SSD %.1f%% within 5 degrees, PCA %.1f%%\n", trials,
            100.0 * ssd5 / trials, 100.0 * pca5 / trials);
        }
      }
      if (trials == 0)
      {
        throw cw::InputError(a->Directory, "", "no model could be read and aligned");
      }
      const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      auto rate = [&](int k) { return static_cast<double>(k) / trials; };
      nlohmann::ordered_json out;
      out["models"] = files.size() - failed.size();
      out["trials"] = trials;
      out["bandwidth"] = a->Bandwidth;
      out["seed"] = a->Seed;
      out["ssd"] = { { "within_5", rate(ssd5) }, { "within_10", rate(ssd10) },
        { "fits_like_5", rate(ssdFit5) }, { "fits_like_10", rate(ssdFit10) },
        { "mean_seconds", ssdSeconds / trials } };
      out["pca"] = { { "within_5", rate(pca5) }, { "within_10", rate(pca10) },
        { "fits_like_5", rate(pcaFit5) }, { "fits_like_10", rate(pcaFit10) },
        { "mean_seconds", pcaSeconds / trials } };
      out["failed"] = failed;
      out["seconds"] = seconds;
      if (a->Json)
      {
        out["trial_rows"] = rows;
        std::cout << out.dump() << "\n";
      }
      else
      {
        std::printf("%d trials on %zu models (%zu unreadable), B = %d, seed %u, %.1f s\n", trials,
          files.size() - failed.size(), failed.size(), a->Bandwidth, a->Seed, seconds);
        std::printf("  SSD: %5.1f%% within 5 degrees, %5.1f%% within 10; fitting like the "
                    "truth turned 5 / 10 degrees (or better): %5.1f%% / %5.1f%%; %.3f s a pair\n",
          100 * rate(ssd5), 100 * rate(ssd10), 100 * rate(ssdFit5), 100 * rate(ssdFit10),
          ssdSeconds / trials);
        std::printf("  PCA: %5.1f%% within 5 degrees, %5.1f%% within 10; fitting like the "
                    "truth turned 5 / 10 degrees (or better): %5.1f%% / %5.1f%%; %.3f s a pair\n",
          100 * rate(pca5), 100 * rate(pca10), 100 * rate(pcaFit5), 100 * rate(pcaFit10),
          pcaSeconds / trials);
      }
      return static_cast<int>(ExitOk);
    } };
}

} // namespace cwcli
