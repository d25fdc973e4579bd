// `cutaway eval-align DIR [--labels labels.csv] [--trials N] [--seed S] [--bandwidth B]
//  [--limit N] [--every K] [--deform] [--rigid] [--finish N] [--max-anisotropy X]
//  [--plot CURVE.png] [--json]`: the random-copy alignment trial (cwAlignmentEvaluation.h) for
// every model under DIR (or every row of the labels file): the
// model against a randomly turned, scaled, moved, re-tessellated and noised copy of itself,
// mirrored in every other trial, aligned by the optimal SSD method (section 6.1) and by the PCA
// baseline (section 8.3). With --deform the copy is first deformed like a member of the
// model's class (anisotropic scale up to +-33% along random axes, a bend, 8% of the surface
// cut away) and mirrored in every third trial (issue 23). --plot draws the cumulative
// rotation-error curves of Fig. 14 (share of trials within alpha degrees).
// Prints the share of trials within 5 and 10 degrees for each, and the share that fit like
// the truth turned by 5 (10) degrees or better (SSD distance at most that of the truth turned
// by that angle, within the angle counting too): a model with a symmetry (most are
// mirror-symmetric) has several equally good placements, of which the angle counts only one.
// "Within 10 degrees up to symmetry": the chosen rotation, placed with the true centre and
// scale, puts the surface (RMS distance both ways) no farther from its true placement than the
// truth turned by 10 degrees does; the curves' "up to symmetry" angle is min(angle, 10 x that
// distance / the 10-degree one) (placement error grows about linearly with small angles).
#include "cwChartPlot.h"
#include "cwCli.h"

#include "cwAlignmentEvaluation.h"
#include "cwModelReader.h"
#include "cwModelRenderer.h"
#include "cwRetrievalEvaluation.h"
#include "cwShapeIndex.h"
#include "cwShapeSearchModel.h"

#include <nlohmann/json.hpp>

#include <vtkImageData.h>
#include <vtkNew.h>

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
    std::string Directory, Labels, Plot;
    int Trials = 1, Bandwidth = 16, Limit = 0, Candidates = 6, Every = 1;
    unsigned Seed = 2004;
    bool Json = false, Deform = false, Rigid = false;
    cw::ClassMemberDeformation Deformation;
    cw::AlignmentParameters Aligner;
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
  sub->add_option("--every", a->Every, "Only every K-th model (a spread over the classes)")
    ->capture_default_str()
    ->check(CLI::Range(1, 100000));
  sub->add_flag("--deform", a->Deform,
    "Deform each copy like a class member (anisotropic scale, bend, 8% cut away); mirror "
    "every third");
  sub
    ->add_option("--anisotropy", a->Deformation.Anisotropy,
      "--deform: scale factors in [1 - a, 1 + a] along random axes")
    ->capture_default_str()
    ->check(CLI::Range(0.0, 0.9));
  sub->add_option("--bend", a->Deformation.Bend, "--deform: bend (deflection / RMS radius)")
    ->capture_default_str()
    ->check(CLI::Range(0.0, 1.0));
  sub->add_option("--cut-away", a->Deformation.CutAway, "--deform: fraction of the area cut away")
    ->capture_default_str()
    ->check(CLI::Range(0.0, 0.5));
  sub->add_option("--finish", a->Aligner.Finish, "Candidates taken through the surface ICP")
    ->capture_default_str()
    ->check(CLI::Range(1, 8));
  sub->add_option("--max-anisotropy", a->Aligner.MaxAnisotropy, "Stretch bound of the affine fit")
    ->capture_default_str()
    ->check(CLI::Range(1.0, 4.0));
  sub->add_flag("--rigid", a->Rigid, "Rotation of the rigid fit, not of the affine fit");
  sub->add_option("--plot", a->Plot, "Write the cumulative rotation-error curves as a PNG");
  sub->add_flag("--json", a->Json, "Print JSON (with one row per trial)");

  return { sub,
    [a]()
    {
      namespace fs = std::filesystem;
      if (PreparePlot(a->Plot) != ExitOk)
      {
        return static_cast<int>(ExitNoDisplay);
      }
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
      if (a->Every > 1)
      {
        std::vector<std::string> spread;
        for (std::size_t i = 0; i < files.size(); i += static_cast<std::size_t>(a->Every))
        {
          spread.push_back(files[i]);
        }
        files = std::move(spread);
      }
      if (a->Limit > 0 && files.size() > static_cast<std::size_t>(a->Limit))
      {
        files.resize(a->Limit);
      }
      if (files.empty())
      {
        throw cw::InputError(a->Directory, "", "no model files to evaluate");
      }
      cw::AlignmentParameters p = a->Aligner;
      p.Anisotropic = !a->Rigid;
      p.Bandwidth = a->Bandwidth;
      p.Candidates = a->Candidates;
      std::mt19937 rng(a->Seed);
      int trials = 0, ssd5 = 0, ssd10 = 0, pca5 = 0, pca10 = 0, count = 0;
      int ssdFit5 = 0, ssdFit10 = 0, pcaFit5 = 0, pcaFit10 = 0;
      int ssdOriented = 0, pcaOriented = 0; // within 10 degrees up to a symmetry
      double ssdSeconds = 0.0, pcaSeconds = 0.0;
      std::vector<double> ssdErrors, pcaErrors, ssdSymmetric, pcaSymmetric, ssdTimes;
      const cw::ClassMemberDeformation deformation = a->Deformation;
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
          const bool mirror = a->Deform ? (count++ % 3) == 2 : (count++ % 2) == 1;
          cw::AlignmentTrial r;
          try
          {
            r = cw::RunAlignmentTrial(
              mesh, rng, mirror, p, 0.005, 200000, a->Deform ? &deformation : nullptr);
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
          const double ssdSym = r.SsdSymmetricError, pcaSym = r.PcaSymmetricError;
          ssdOriented += ssdSym <= 10.0;
          pcaOriented += pcaSym <= 10.0;
          ssdErrors.push_back(r.SsdError);
          pcaErrors.push_back(r.PcaError);
          ssdSymmetric.push_back(ssdSym);
          pcaSymmetric.push_back(pcaSym);
          ssdTimes.push_back(r.SsdSeconds);
          ssdSeconds += r.SsdSeconds;
          pcaSeconds += r.PcaSeconds;
          rows.push_back(
            { { "model", rel }, { "mirror", mirror }, { "ssd_error_degrees", r.SsdError },
              { "pca_error_degrees", r.PcaError }, { "ssd_distance", r.Ssd.Distance },
              { "pca_distance", r.Pca.Distance }, { "truth_distance", r.TruthDistance },
              { "distance_5", r.Distance5 }, { "distance_10", r.Distance10 },
              { "ssd_placement", r.SsdPlacement }, { "pca_placement", r.PcaPlacement },
              { "placement_10", r.Placement10 }, { "ssd_symmetric_degrees", ssdSym },
              { "pca_symmetric_degrees", pcaSym }, { "ssd_seconds", r.SsdSeconds } });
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
      // Fig. 14: the share of trials within alpha degrees, alpha = 0..180.
      auto cumulative = [&](std::vector<double> e)
      {
        std::sort(e.begin(), e.end());
        std::vector<double> share(181);
        for (int alpha = 0; alpha <= 180; ++alpha)
        {
          share[alpha] =
            static_cast<double>(std::upper_bound(e.begin(), e.end(), alpha) - e.begin()) / e.size();
        }
        return share;
      };
      const auto ssdCurve = cumulative(ssdErrors), pcaCurve = cumulative(pcaErrors);
      const auto ssdSymCurve = cumulative(ssdSymmetric), pcaSymCurve = cumulative(pcaSymmetric);
      std::sort(ssdTimes.begin(), ssdTimes.end());
      const double medianSeconds = ssdTimes.size() % 2
        ? ssdTimes[ssdTimes.size() / 2]
        : 0.5 * (ssdTimes[ssdTimes.size() / 2 - 1] + ssdTimes[ssdTimes.size() / 2]);
      if (!a->Plot.empty())
      {
        std::vector<double> x(181);
        for (int alpha = 0; alpha <= 180; ++alpha)
        {
          x[alpha] = alpha / 180.0;
        }
        const std::vector<cw::PlotCurve> curves = { { "SSD", { { 220, 30, 30 } }, x, ssdCurve },
          { "PCA", { { 30, 60, 220 } }, x, pcaCurve },
          { "SSD up to symmetry", { { 245, 160, 160 } }, x, ssdSymCurve },
          { "PCA up to symmetry", { { 150, 170, 245 } }, x, pcaSymCurve } };
        cw::PlotAxes axes;
        axes.XTitle = "Rotation error (degrees)";
        axes.YTitle = "Aligned";
        axes.XTicks = { { "0", "90", "180" } };
        axes.YTicks = { { "0", "50%", "100%" } };
        axes.LegendAtBottom = true;
        const auto image = cw::RenderCurvePlot(curves, axes, 640, 480);
        cw::WritePng(image, a->Plot);
      }
      nlohmann::ordered_json out;
      out["models"] = files.size() - failed.size();
      out["trials"] = trials;
      out["deform"] = a->Deform;
      out["bandwidth"] = a->Bandwidth;
      out["seed"] = a->Seed;
      out["ssd"] = { { "within_5", rate(ssd5) }, { "within_10", rate(ssd10) },
        { "fits_like_5", rate(ssdFit5) }, { "fits_like_10", rate(ssdFit10) },
        { "within_10_up_to_symmetry", rate(ssdOriented) }, { "mean_seconds", ssdSeconds / trials },
        { "median_seconds", medianSeconds }, { "cumulative", ssdCurve },
        { "cumulative_up_to_symmetry", ssdSymCurve } };
      out["pca"] = { { "within_5", rate(pca5) }, { "within_10", rate(pca10) },
        { "fits_like_5", rate(pcaFit5) }, { "fits_like_10", rate(pcaFit10) },
        { "within_10_up_to_symmetry", rate(pcaOriented) }, { "mean_seconds", pcaSeconds / trials },
        { "cumulative", pcaCurve }, { "cumulative_up_to_symmetry", pcaSymCurve } };
      out["failed"] = failed;
      out["seconds"] = seconds;
      if (a->Json)
      {
        out["trial_rows"] = rows;
        std::cout << out.dump() << "\n";
      }
      else
      {
        std::printf("%d %s trials on %zu models (%zu unreadable), B = %d, seed %u, %.1f s\n",
          trials, a->Deform ? "deformed-copy" : "self-copy", files.size() - failed.size(),
          failed.size(), a->Bandwidth, a->Seed, seconds);
        std::printf("  SSD: %5.1f%% within 5 degrees, %5.1f%% within 10, %5.1f%% within 10 up "
                    "to symmetry; fitting like the truth turned 5 / 10 degrees (or "
                    "better): %5.1f%% / %5.1f%%; %.3f s a pair (median %.3f)\n",
          100 * rate(ssd5), 100 * rate(ssd10), 100 * rate(ssdOriented), 100 * rate(ssdFit5),
          100 * rate(ssdFit10), ssdSeconds / trials, medianSeconds);
        std::printf("  PCA: %5.1f%% within 5 degrees, %5.1f%% within 10, %5.1f%% within 10 up "
                    "to symmetry; fitting like the truth turned 5 / 10 degrees (or "
                    "better): %5.1f%% / %5.1f%%; %.3f s a pair\n",
          100 * rate(pca5), 100 * rate(pca10), 100 * rate(pcaOriented), 100 * rate(pcaFit5),
          100 * rate(pcaFit10), pcaSeconds / trials);
        if (!a->Plot.empty())
        {
          std::printf("cumulative rotation-error plot: %s\n", a->Plot.c_str());
        }
      }
      return static_cast<int>(ExitOk);
    } };
}

} // namespace cwcli
