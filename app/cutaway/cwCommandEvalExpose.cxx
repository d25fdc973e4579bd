// `cutaway eval-expose MODEL [--rig RIG.json] [--size WxH] [--json REPORT.json]
//  [--first N] [--ray-stride N] [--interactive-cuts] [--gpu-measurement]`: the success rate of
// automatic cutaways (issue 5). Every part in turn is the single target of `cutaway expose`;
// it succeeds when its visibility ratio in the final image is >= 0.9 and it was not cut loose
// from its neighbours. Also the "context kept" of each exposure (see cwExpose.h) and its
// median. Views, occlusion graphs and rays are computed once for all targets. Without --rig
// the model is rigged first. Occlusion is measured by fragments (no display needed) unless
// --gpu-measurement; the cuts are exact unless --interactive-cuts.
#include "cwCli.h"

#include "cwAtomicFile.h"
#include "cwExpose.h"
#include "cwIllustrationRenderer.h"
#include "cwModelReader.h"
#include "cwPictureFlags.h"
#include "cwRigModel.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

namespace cwcli
{

Command RegisterEvalExpose(CLI::App& app)
{
  struct Args
  {
    std::string Model, Rig, Json, Size = "512x512", Pictures;
    int First = 0, RayStride = 4;
    bool InteractiveCuts = false, GpuMeasurement = false, NoLegibility = false;
    PictureArgs Picture;
  };
  auto a = std::make_shared<Args>();
  CLI::App* sub = app.add_subcommand(
    "eval-expose", "Expose every part as a single target; report success rate and context kept");
  sub->add_option("MODEL", a->Model, "Model file or folder of part files")->required();
  sub->add_option("--rig", a->Rig, "Rig file (default: rig the model first)");
  sub->add_option("--size", a->Size, "Image size WxH")->capture_default_str();
  sub->add_option("--json", a->Json, "Write the per-part report (JSON) here");
  sub->add_option("--first", a->First, "Only the first N parts (0 = all)")->capture_default_str();
  sub->add_option("--ray-stride", a->RayStride, "A view ray every N pixels")
    ->capture_default_str()
    ->check(CLI::Range(1, 64));
  sub->add_flag("--interactive-cuts", a->InteractiveCuts,
    "Cut on the interactive path (convex clipping, capped) instead of the exact CGAL one: "
    "minutes faster on atlas-sized parts");
  sub->add_flag("--gpu-measurement", a->GpuMeasurement,
    "Occlusion graphs and verification by ID renders on the GPU instead of by software "
    "rasterization");
  sub->add_option("--pictures", a->Pictures, "Write each exposure's picture here (NAME.png)");
  sub->add_flag("--no-legibility", a->NoLegibility,
    "Do not render the final pictures (no contrast or extent measured; no display needed)");
  AddExposePictureOptions(sub, a->Picture); // framed, labelled, callouts (issue 18)

  return { sub,
    [a]()
    {
      ExposeOptions options;
      std::tie(options.Width, options.Height) = ParseSize(a->Size);
      options.RayStride = a->RayStride;
      options.CutModel.Interactive = a->InteractiveCuts;
      options.RenderedMeasurement = a->GpuMeasurement;
      cw::Diagnostics diag;
      auto model = LoadModel(a->Model, diag, true);
      const bool pictures = !a->NoLegibility;
      if (!pictures && !a->Pictures.empty())
      {
        throw UsageError("--pictures needs the pictures: drop --no-legibility");
      }
      const std::string why = a->GpuMeasurement || pictures ? PrepareRendering() : std::string();
      if (!why.empty())
      {
        std::cerr << "cutaway: error: " << why << "\n";
        return static_cast<int>(ExitNoDisplay);
      }
      const cw::Rig rig = a->Rig.empty() ? cw::RigModel(model, a->Model) : cw::ReadRig(a->Rig);
      ExposeSession session(model, rig, options);
      auto t0 = std::chrono::steady_clock::now();
      session.Prepare();
      const double prepare =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

      const int n = static_cast<int>(cw::GetNumberOfParts(model));
      const int count = a->First > 0 ? std::min(a->First, n) : n;
      nlohmann::ordered_json parts = nlohmann::ordered_json::array();
      int ok = 0;
      std::vector<double> context;
      double solve = 0, cut = 0, verify = 0;
      int fallbacks = 0, removals = 0; // exposures needing another view / a part removed whole
      std::vector<double> contrasts, extents;
      int readable = 0, large = 0, calloutCount = 0;
      double renderSeconds = 0;
      for (int i = 0; i < count; ++i)
      {
        const ExposeResult r = session.Expose({ i });
        const double vis = r.Visibility.empty() ? 0.0 : r.Visibility[0];
        const bool loose = !r.TargetCutLoose.empty() && r.TargetCutLoose[0];
        const bool success = r.View >= 0 && vis >= options.VisibilityGoal && !loose;
        ok += success;
        context.push_back(r.ContextKept);
        solve += r.SolveSeconds;
        cut += r.CutSeconds;
        verify += r.VerifySeconds;
        int cutParts = 0, removed = 0;
        for (int p = 0; p < n; ++p)
        {
          cutParts += r.Cut.Cut.empty() ? 0 : r.Cut.Cut[p];
          removed += r.Cut.Removed.empty() ? 0 : r.Cut.Removed[p];
        }
        // The final picture, as `cutaway expose` draws it, and what a viewer sees in it.
        nlohmann::ordered_json seen;
        if (pictures && r.View >= 0)
        {
          const auto r0 = std::chrono::steady_clock::now();
          const std::string name = cw::GetPartName(model, i);
          const cw::IllustrationStyle style =
            MakePictureStyle(a->Picture, model, a->Model, { name });
          cw::RenderOptions ro;
          ro.Width = options.Width;
          ro.Height = options.Height;
          ro.Camera = session.Views()[r.View].Camera;
          cw::IllustrationReport pic;
          auto image = cw::RenderIllustration(r.Cut.Model, ro, style, pic);
          if (!a->Pictures.empty())
          {
            std::string file = name;
            for (char& ch : file)
            {
              const bool plain =
                std::isalnum(static_cast<unsigned char>(ch)) || ch == '-' || ch == '_' || ch == '.';
              ch = plain ? ch : '_';
            }
            std::error_code ec;
            std::filesystem::create_directories(a->Pictures, ec);
            cw::WritePng(image, a->Pictures + "/" + file + ".png");
          }
          renderSeconds +=
            std::chrono::duration<double>(std::chrono::steady_clock::now() - r0).count();
          const cw::TargetLegibility m =
            pic.Targets.empty() ? cw::TargetLegibility() : pic.Targets[0];
          const bool callout = !pic.CalloutTargets.empty();
          contrasts.push_back(m.Contrast);
          extents.push_back(m.Extent);
          readable += m.Contrast >= 30.0;
          large += m.Extent >= 0.2 || callout;
          calloutCount += callout;
          seen = { { "contrast", m.Contrast }, { "extent", m.Extent }, { "callout", callout },
            { "framing_zoom", pic.FramingZoom } };
        }
        parts.push_back({ { "name", cw::GetPartName(model, i) },
          { "view", r.View >= 0 ? session.Views()[r.View].Name : "" }, { "visibility", vis },
          { "cut_loose", loose }, { "success", success }, { "context_kept", r.ContextKept },
          { "parts_cut", cutParts }, { "parts_removed", removed },
          { "repair_rounds", r.RepairRoundsUsed }, { "views_tried", r.ViewsTried },
          { "removed_whole", static_cast<int>(r.RemovedWhole.size()) } });
        if (!seen.is_null())
        {
          for (auto it = seen.begin(); it != seen.end(); ++it)
          {
            parts.back()[it.key()] = it.value();
          }
        }
        fallbacks += r.ViewsTried > 1;
        removals += !r.RemovedWhole.empty();
        std::printf("%-48s %-10s vis %.3f ctx %.3f %s%s", cw::GetPartName(model, i).c_str(),
          r.View >= 0 ? session.Views()[r.View].Name.c_str() : "-", vis, r.ContextKept,
          success ? "ok" : "FAIL", loose ? " (cut loose)" : "");
        if (!seen.is_null())
        {
          std::printf("  contrast %.1f extent %.3f%s", seen["contrast"].get<double>(),
            seen["extent"].get<double>(), seen["callout"].get<bool>() ? " callout" : "");
        }
        std::printf("\n");
        std::fflush(stdout);
      }
      std::vector<double> sorted = context;
      std::sort(sorted.begin(), sorted.end());
      const double median = sorted.empty() ? 0.0
        : sorted.size() % 2                ? sorted[sorted.size() / 2]
                            : 0.5 * (sorted[sorted.size() / 2 - 1] + sorted[sorted.size() / 2]);
      std::printf("success %d / %d = %.1f%%, median context kept %.3f (%d needed another view, "
                  "%d a part removed whole)\n",
        ok, count, count ? 100.0 * ok / count : 0.0, median, fallbacks, removals);
      auto medianOf = [](std::vector<double> v)
      {
        std::sort(v.begin(), v.end());
        return v.empty() ? 0.0
          : v.size() % 2 ? v[v.size() / 2]
                         : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
      };
      const int measured = static_cast<int>(contrasts.size());
      if (measured > 0)
      {
        std::printf("legibility: contrast >= 30 for %d / %d (%.1f%%), median contrast %.1f; "
                    "extent >= 0.2 or a callout for %d / %d (%.1f%%), median extent %.3f, %d "
                    "callouts\n",
          readable, measured, 100.0 * readable / measured, medianOf(contrasts), large, measured,
          100.0 * large / measured, medianOf(extents), calloutCount);
      }
      if (!a->Json.empty())
      {
        nlohmann::ordered_json out;
        out["model"] = a->Model;
        out["size"] = a->Size;
        out["cuts"] = a->InteractiveCuts ? "interactive" : "exact";
        out["measurement"] = a->GpuMeasurement ? "gpu" : "fragments";
        out["views"] = static_cast<int>(session.Views().size());
        out["views_from_rig"] = session.ViewsFromRig();
        out["targets"] = count;
        out["successes"] = ok;
        out["success_rate"] = count ? static_cast<double>(ok) / count : 0.0;
        out["median_context_kept"] = median;
        out["needed_another_view"] = fallbacks;
        out["needed_a_part_removed_whole"] = removals;
        if (measured > 0)
        {
          out["legibility"] = { { "measured", measured }, { "contrast_at_least_30", readable },
            { "contrast_share", static_cast<double>(readable) / measured },
            { "median_contrast", medianOf(contrasts) }, { "extent_ok", large },
            { "extent_share", static_cast<double>(large) / measured },
            { "median_extent", medianOf(extents) }, { "callouts", calloutCount } };
        }
        out["timings"] = { { "prepare_s", prepare }, { "solve_s", solve }, { "cut_s", cut },
          { "verify_s", verify }, { "pictures_s", renderSeconds } };
        out["parts"] = parts;
        cw::AtomicWriteBytes(a->Json, out.dump(2) + "\n");
      }
      return static_cast<int>(ExitOk);
    } };
}

} // namespace cwcli
