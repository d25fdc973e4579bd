// `cutaway eval-retrieval DB --labels labels.csv [--folds K] [--axis-permutations R]
//  [--plot PR.png] [--exact] [--json]`:
// every labelled model of the index queries all the others; prints nearest neighbour, first
// tier, second tier and DCG (Princeton Shape Benchmark definitions) for the SSD descriptor
// (Funkhouser et al. 2004, section 5; compressed as in 7.2, or --exact for the full grids)
// and for the D2 shape distribution, and draws their precision-recall curves.
//
// Two protocols for the compressed SSD (issue 22): "SSD" uses the index's own basis, which
// was trained on the models being evaluated; "SSD-HELDOUT" compresses each query, and what
// it is compared with, in a basis trained without the query's class (leave one class out,
// or --folds K: k-fold by class; cw::ComputeHeldOutSsdDistances). The held-out figures are
// the honest ones. They need every model's full descriptor in memory (2 MB at 64^3).
// --axis-permutations R adds "SSD-HELDOUT-PERM": the same, also searching the axis
// permutations that near-degenerate principal variances (ratio >= R) allow.
#include "cwChartPlot.h"
#include "cwCli.h"

#include "cwAxisPermutation.h"
#include "cwHeldOutRetrieval.h"

#include "cwModelReader.h"
#include "cwModelRenderer.h"
#include "cwRetrievalEvaluation.h"
#include "cwShapeIndex.h"

#include <vtkImageData.h>
#include <vtkUnsignedCharArray.h>

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <map>
#include <memory>
#include <thread>

namespace cwcli
{

namespace
{
// The index's messages start with the database path; InputError adds it again.
std::string WithoutPrefix(const std::string& message, const std::string& database)
{
  const std::string prefix = database + ": ";
  return message.rfind(prefix, 0) == 0 ? message.substr(prefix.size()) : message;
}
} // namespace

Command RegisterEvalRetrieval(CLI::App& app)
{
  struct Args
  {
    std::string Database, Labels, Plot;
    bool Exact = false, Json = false;
    int Threads = 2;
    int Folds = 0;
    double Permutations = 0.0;
  };
  auto a = std::make_shared<Args>();
  CLI::App* sub =
    app.add_subcommand("eval-retrieval", "Retrieval scores of SSD and D2 over a labelled index");
  sub->add_option("DB", a->Database, "Database folder made by `cutaway index`")->required();
  sub->add_option("--labels", a->Labels, "CSV with a header, rows class,relpath")
    ->required()
    ->check(CLI::ExistingFile);
  sub->add_option("--plot", a->Plot, "Write the precision-recall curves as a PNG");
  sub->add_flag(
    "--exact", a->Exact, "Rank with the full SSD grids too (slow), besides the compressed");
  sub
    ->add_option(
      "--folds", a->Folds, "Held-out protocol: 0 = leave one class out, K >= 2 = k-fold by class")
    ->capture_default_str()
    ->check(CLI::Range(0, 100000));
  sub
    ->add_option("--axis-permutations", a->Permutations,
      "Held-out protocol also searching axis permutations where two principal variances are "
      "within this ratio (0 < R <= 1; row SSD-HELDOUT-PERM)")
    ->check(CLI::Range(0.0, 1.0));
  sub->add_option("--threads", a->Threads, "Threads")
    ->capture_default_str()
    ->check(CLI::Range(1, 256));
  sub->add_flag("--json", a->Json, "Print JSON");

  return { sub,
    [a]()
    {
      if (a->Folds == 1)
      {
        throw UsageError("--folds 1 would hold out every class at once: use 0 (leave one "
                         "class out) or K >= 2");
      }
      if (PreparePlot(a->Plot) != ExitOk)
      {
        return static_cast<int>(ExitNoDisplay);
      }
      std::unique_ptr<cw::ShapeIndex> index;
      std::vector<std::pair<std::string, std::string>> rows;
      try
      {
        index = std::make_unique<cw::ShapeIndex>(a->Database);
        rows = cw::ReadShapeLabels(a->Labels);
      }
      catch (const std::runtime_error& e)
      {
        throw cw::InputError(a->Database, "", WithoutPrefix(e.what(), a->Database));
      }
      std::map<std::string, std::string> labelOf;
      for (const auto& [cls, rel] : rows)
      {
        labelOf[rel] = cls;
      }
      std::map<std::string, int> classId;
      const std::size_t N = index->Size();
      std::vector<int> classes(N, -1);
      std::size_t labelled = 0;
      for (std::size_t i = 0; i < N; ++i)
      {
        const auto it = labelOf.find(index->Entries()[i].Model);
        if (it != labelOf.end())
        {
          classes[i] = classId.emplace(it->second, static_cast<int>(classId.size())).first->second;
          ++labelled;
        }
      }
      if (labelled < 2)
      {
        throw cw::InputError(a->Labels, "", "fewer than 2 models of the index are labelled");
      }
      const auto start = std::chrono::steady_clock::now();
      std::vector<double> ssd(N * N), d2(N * N);
      for (std::size_t q = 0; q < N; ++q)
      {
        cw::CompressedSsdDistances(index->Compressed(q), index->Compressed(0), N,
          index->Dimensions(), ssd.data() + q * N, nullptr, a->Threads);
        const auto hq = index->D2(q);
        for (std::size_t i = 0; i < N; ++i)
        {
          d2[q * N + i] = cw::ShapeDistributionDistance(hq, index->D2(i));
        }
      }
      struct Row
      {
        std::string Name;
        cw::RetrievalScores Scores;
        std::array<unsigned char, 3> Color;
      };
      std::vector<Row> table;
      table.push_back({ "SSD", cw::EvaluateRetrieval(ssd, classes), { { 200, 30, 30 } } });

      // The full grids, from the records (E recomputed), in parallel.
      std::vector<cw::SsdGrid> grids(N);
      {
        std::vector<std::string> errors(static_cast<std::size_t>(a->Threads));
        std::vector<std::thread> pool;
        for (int t = 0; t < a->Threads; ++t)
        {
          pool.emplace_back(
            [&, t]()
            {
              try
              {
                for (std::size_t i = t; i < N; i += a->Threads)
                {
                  grids[i] = index->Grid(i);
                }
              }
              catch (const std::exception& e)
              {
                errors[t] = e.what();
              }
            });
        }
        for (auto& th : pool)
        {
          th.join();
        }
        for (const auto& e : errors)
        {
          if (!e.empty())
          {
            throw cw::InputError(a->Database, "", WithoutPrefix(e, a->Database));
          }
        }
      }
      const auto heldOutStart = std::chrono::steady_clock::now();
      cw::HeldOutDistances held;
      {
        std::vector<cw::SsdDescriptor> descriptors(N);
        std::vector<std::thread> pool;
        for (int t = 0; t < a->Threads; ++t)
        {
          pool.emplace_back(
            [&, t]()
            {
              for (std::size_t i = t; i < N; i += a->Threads)
              {
                descriptors[i] = cw::ToComponents(grids[i]);
              }
            });
        }
        for (auto& th : pool)
        {
          th.join();
        }
        std::vector<const cw::SsdDescriptor*> pointers;
        for (const auto& d : descriptors)
        {
          pointers.push_back(&d);
        }
        cw::HeldOutOptions ho;
        ho.Folds = a->Folds;
        ho.Dimensions = index->Dimensions();
        ho.Threads = a->Threads;
        if (a->Permutations > 0.0)
        {
          ho.DegenerateRatio = a->Permutations;
          for (const auto& g : grids)
          {
            ho.AxisVariances.push_back(cw::BoundaryAxisVariances(g));
          }
        }
        try
        {
          held = cw::ComputeHeldOutSsdDistances(pointers, classes, ho);
        }
        catch (const std::invalid_argument& e)
        {
          throw cw::InputError(a->Labels, "", e.what());
        }
      }
      const double heldOutSeconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - heldOutStart).count();
      table.push_back(
        { "SSD-HELDOUT", cw::EvaluateRetrieval(held.Distances, classes), { { 120, 0, 160 } } });
      if (!held.PermutedDistances.empty())
      {
        table.push_back({ "SSD-HELDOUT-PERM",
          cw::EvaluateRetrieval(held.PermutedDistances, classes), { { 0, 150, 60 } } });
      }
      if (a->Exact)
      {
        std::vector<double> exact(N * N);
        std::vector<std::thread> pool;
        for (int t = 0; t < a->Threads; ++t)
        {
          pool.emplace_back(
            [&, t]()
            {
              for (std::size_t q = t; q < N; q += a->Threads)
              {
                for (std::size_t i = 0; i < N; ++i)
                {
                  exact[q * N + i] = cw::SsdDistance(grids[q], grids[i]).Distance;
                }
              }
            });
        }
        for (auto& th : pool)
        {
          th.join();
        }
        table.push_back({ "SSD-FULL", cw::EvaluateRetrieval(exact, classes), { { 230, 140, 0 } } });
      }
      table.push_back({ "D2", cw::EvaluateRetrieval(d2, classes), { { 30, 60, 200 } } });
      const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

      if (!a->Plot.empty())
      {
        std::vector<cw::PlotCurve> curves;
        for (const auto& r : table)
        {
          curves.push_back({ r.Name, r.Color, r.Scores.Recall, r.Scores.Precision });
        }
        const auto image = cw::RenderCurvePlot(curves, cw::PlotAxes{}, 640, 480);
        cw::WritePng(image, a->Plot);
      }
      if (a->Json)
      {
        nlohmann::json out;
        out["models"] = N;
        out["labelled"] = labelled;
        out["classes"] = classId.size();
        out["seconds"] = seconds;
        out["held_out"] = { { "protocol",
                              a->Folds == 0 ? "leave-one-class-out" : "k-fold-by-class" },
          { "folds", held.Folds.size() }, { "seconds", heldOutSeconds } };
        for (const auto& r : table)
        {
          out["descriptors"][r.Name] = { { "nearest_neighbor", r.Scores.NearestNeighbor },
            { "first_tier", r.Scores.FirstTier }, { "second_tier", r.Scores.SecondTier },
            { "dcg", r.Scores.Dcg }, { "queries", r.Scores.Queries }, { "recall", r.Scores.Recall },
            { "precision", r.Scores.Precision } };
        }
        std::cout << out.dump(2) << "\n";
      }
      else
      {
        std::printf("%zu models, %zu labelled in %zu classes\n", N, labelled, classId.size());
        std::printf("SSD: the index's basis (trained on these models); SSD-HELDOUT: each query "
                    "in a basis trained without its class (%s, %zu folds)\n",
          a->Folds == 0 ? "leave one class out" : "k-fold by class", held.Folds.size());
        std::printf("held-out bases: %.1f s; all rankings: %.1f s\n", heldOutSeconds, seconds);
        std::printf("%-16s %8s %8s %8s %8s\n", "descriptor", "NN", "1st-tier", "2nd-tier", "DCG");
        for (const auto& r : table)
        {
          std::printf("%-16s %7.1f%% %7.1f%% %7.1f%% %7.1f%%\n", r.Name.c_str(),
            100 * r.Scores.NearestNeighbor, 100 * r.Scores.FirstTier, 100 * r.Scores.SecondTier,
            100 * r.Scores.Dcg);
        }
        if (!a->Plot.empty())
        {
          std::printf("precision-recall plot: %s\n", a->Plot.c_str());
        }
      }
      return static_cast<int>(ExitOk);
    } };
}

} // namespace cwcli
