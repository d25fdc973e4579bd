// `cutaway index DIR -o DB [--labels labels.csv] [--jobs N] [--dimensions K] [--retrain]
//  [--no-thumbnails] [--quiet]`: builds or updates the shape index of every model under DIR
// (Funkhouser et al. 2004, section 7.3: keywords, SSD and D2 descriptors, a 160x120 thumbnail
// per model). Incremental and resumable: only new or changed files (size, mtime) are read,
// and an interrupted run (Ctrl-C, kill, crash) keeps what it finished and never leaves the
// database unreadable. Format: filters/shape_search/README.md.
//
// Under mpirun (`mpirun -np N cutaway index ...`) every rank describes the models of its shard
// (the i-th model of the sorted walk belongs to rank i % N), the ranks meet, and rank 0 merges
// the records into basis, descriptors and catalog: the same database one process builds. A
// failure on any rank fails the run (each failed rank says so; rank 0 names them all) and
// leaves the catalog as it was. Without mpirun no MPI call is made.
#include "cwCli.h"
#include "cwProgressLine.h"

#include "cwAtomicFile.h"
#include "cwModelRenderer.h"
#include "cwMpi.h"
#ifdef CUTAWAY_HAVE_FAISS
#include "cwFaissSearch.h"
#endif
#include "cwShapeIndex.h"

#include <chrono>
#include <csignal>
#include <cstdio>
#include <exception>
#include <iostream>
#include <memory>
#include <thread>

#include <unistd.h>

namespace cwcli
{

namespace
{
volatile std::sig_atomic_t Interrupted = 0;
void OnInterrupt(int)
{
  Interrupted = 1;
}

/// What a failed BuildShapeIndex becomes on the command line: a WriteError stays one (exit
/// 4), any other runtime_error is bad input naming the database (exit 3).
[[noreturn]] void RethrowAsCliError(const std::exception_ptr& failure, const std::string& db)
{
  try
  {
    std::rethrow_exception(failure);
  }
  catch (const cw::WriteError&)
  {
    throw;
  }
  catch (const std::runtime_error& e)
  {
    throw cw::InputError(db, "", e.what());
  }
}
} // namespace

Command RegisterIndex(CLI::App& app)
{
  struct Args
  {
    std::string Root, Database, Labels, Transform = cw::DefaultIndexDistanceTransform().Name();
    int Jobs = 1, Dimensions = 100, IvfPq = 0;
    bool Retrain = false, NoThumbnails = false, Quiet = false, NoLightField = false;
  };
  auto a = std::make_shared<Args>();
  CLI::App* sub =
    app.add_subcommand("index", "Build or update a shape index of the models in a folder");
  sub
    ->add_option("DIR", a->Root, "Folder of models (walked recursively; every format `info` reads)")
    ->required()
    ->check(CLI::ExistingDirectory);
  sub->add_option("-o,--output", a->Database, "Database folder (created or updated)")->required();
  sub
    ->add_option(
      "--labels", a->Labels, "CSV with a header, rows class,relpath (for eval-retrieval)")
    ->check(CLI::ExistingFile);
  sub->add_option("--jobs", a->Jobs, "Worker threads reading and describing models")
    ->capture_default_str()
    ->check(CLI::Range(1, 256));
  sub
    ->add_option(
      "--dimensions", a->Dimensions, "PCA dimensions per flip component (1600 numbers at 100)")
    ->capture_default_str()
    ->check(CLI::Range(1, 1000));
  sub
    ->add_option("--distance-transform", a->Transform,
      "What the SSD grids' E holds: squared (the paper's d^2), truncated:W or gaussian:W (W "
      "voxels), optionally /mean (changing it retrains the basis)")
    ->capture_default_str();
  sub
    ->add_option("--ivfpq", a->IvfPq,
      "Also train a FAISS IVF-PQ of LISTS inverted lists for `search --engine faiss-ivfpq`")
    ->check(CLI::Range(1, 1 << 20));
  sub->add_flag("--retrain", a->Retrain, "Retrain the PCA basis even if the old one still fits");
  sub->add_flag("--no-thumbnails", a->NoThumbnails, "Do not render thumbnails");
  sub->add_flag("--no-light-field", a->NoLightField,
    "Do not store light fields (search then ranks by SSD alone)");
  sub->add_flag("-q,--quiet", a->Quiet, "No progress bar");

  return { sub,
    [a]()
    {
      cw::ShapeIndexOptions o;
      o.Root = a->Root;
      o.Database = a->Database;
      o.Labels = a->Labels;
      o.Jobs = a->Jobs;
      o.Dimensions = a->Dimensions;
      o.Retrain = a->Retrain;
      o.LightField = !a->NoLightField;
      try
      {
        o.DistanceTransform = cw::ParseSsdDistanceTransform(a->Transform);
      }
      catch (const std::invalid_argument& e)
      {
        throw UsageError(std::string("--distance-transform: ") + e.what());
      }
      if (!a->NoThumbnails)
      {
        const std::string why = PrepareRendering();
        if (why.empty())
        {
          o.Thumbnail = [](vtkPartitionedDataSetCollection* model, const std::string& path)
          {
            cw::RenderOptions r;
            r.Width = 160;
            r.Height = 120;
            cw::WritePng(cw::RenderModel(model, r), path);
          };
        }
        else
        {
          std::cerr << "cutaway: warning: no thumbnails: " << why << "\n";
        }
      }
      // On a terminal the progress line (cwProgressLine.h); into a pipe or a file, a line per
      // tenth, for logs.
      const bool tty = ::isatty(2) != 0;
      ProgressLine line("index");
      int lastPercent = -1;
      std::string lastStage;
      o.Progress = [&](const cw::ShapeIndexProgress& p)
      {
        if (!a->Quiet && !Quiet() && p.Total > 0)
        {
          const int percent = static_cast<int>(100 * p.Done / p.Total);
          if (tty)
          {
            line.Report(p.Stage + " " + std::to_string(p.Done) + "/" + std::to_string(p.Total),
              static_cast<double>(p.Done) / p.Total);
          }
          else if (percent / 10 != lastPercent / 10 || p.Stage != lastStage)
          {
            std::fprintf(stderr, "%s: %d%% (%zu/%zu)\n", p.Stage.c_str(), percent, p.Done, p.Total);
          }
          lastPercent = percent;
          lastStage = p.Stage;
        }
        return Interrupted == 0;
      };
      // Under mpirun each rank describes its shard (model i of the sorted walk goes to rank
      // i % N), all wait for each other, and rank 0 merges the records into the catalog.
      MpiWorld mpi;
      const bool sharded = mpi.Size() > 1;
      o.Shards = mpi.Size();
      o.Shard = mpi.Rank();
      const std::string who = sharded
        ? "rank " + std::to_string(mpi.Rank()) + " of " + std::to_string(mpi.Size()) + ": "
        : std::string();
      if (sharded && mpi.Rank() != 0)
      {
        o.Progress = [](const cw::ShapeIndexProgress&) { return Interrupted == 0; };
      }
      const auto start = std::chrono::steady_clock::now();
      // Ctrl-C stops after the model in hand: its record is written, the catalog untouched.
      auto previous = std::signal(SIGINT, OnInterrupt);
      cw::ShapeIndexReport report;
      std::exception_ptr failure;
      try
      {
        report = cw::BuildShapeIndex(o);
      }
      catch (...)
      {
        failure = std::current_exception();
      }
      std::signal(SIGINT, previous);
      line.Finish(); // before any message
      if (failure && !sharded)
      {
        RethrowAsCliError(failure, a->Database);
      }
      int code = ExitOk;
      std::string error;
      if (failure)
      {
        try
        {
          RethrowAsCliError(failure, a->Database);
        }
        catch (const cw::WriteError& e)
        {
          code = ExitWriteFailed;
          error = e.what();
        }
        catch (const std::exception& e)
        {
          code = ExitBadInput;
          error = e.what();
        }
        catch (...)
        {
          code = ExitBadInput;
          error = "unknown error";
        }
      }
      else if (report.Cancelled)
      {
        code = 130;
        error = "interrupted";
      }
      if (sharded && code != ExitOk)
      {
        // One write, so that the ranks' lines do not interleave.
        std::fputs(("cutaway: error: " + who + error + "\n").c_str(), stderr);
      }
      // Collective: the barrier before the merge, and every rank learns every rank's outcome.
      const std::vector<long long> all = mpi.AllGather(
        { code, static_cast<long long>(report.Reused), static_cast<long long>(report.Computed) });
      std::string failedRanks;
      int firstCode = ExitOk;
      std::size_t reused = 0, computed = 0;
      for (int r = 0; r < mpi.Size(); ++r)
      {
        const int c = static_cast<int>(all[3 * r]);
        reused += static_cast<std::size_t>(all[3 * r + 1]);
        computed += static_cast<std::size_t>(all[3 * r + 2]);
        if (c != ExitOk)
        {
          failedRanks += (failedRanks.empty() ? "" : ", ") + std::to_string(r);
          firstCode = firstCode == ExitOk ? c : firstCode;
        }
      }
      if (!a->Quiet)
      {
        for (const auto& w : report.Warnings)
        {
          std::cerr << "cutaway: warning: " << who << w << "\n";
        }
      }
      if (firstCode == 130)
      {
        if (mpi.Rank() == 0)
        {
          std::cerr << "cutaway: interrupted: " << computed
                    << " models were described and kept; run the same command again to finish\n";
        }
        return 130;
      }
      if (firstCode != ExitOk)
      {
        if (mpi.Rank() == 0)
        {
          const bool several = failedRanks.find(',') != std::string::npos;
          std::fputs(
            ("cutaway: error: indexing failed on rank" + std::string(several ? "s " : " ") +
              failedRanks + " of " + std::to_string(mpi.Size()) + "; the catalog was not changed\n")
              .c_str(),
            stderr);
        }
        return firstCode;
      }
      if (sharded)
      {
        if (mpi.Rank() != 0)
        {
          return static_cast<int>(ExitOk);
        }
        cw::ShapeIndexReport fin;
        try
        {
          fin = cw::FinalizeShapeIndex(o);
        }
        catch (const std::runtime_error& e)
        {
          if (dynamic_cast<const cw::WriteError*>(&e))
          {
            throw cw::WriteError(who + e.what());
          }
          throw cw::InputError(a->Database, "", who + e.what());
        }
        if (!a->Quiet)
        {
          for (const auto& w : fin.Warnings)
          {
            std::cerr << "cutaway: warning: " << who << w << "\n";
          }
        }
        report.Files = fin.Files;
        report.Failed = fin.Failed;
        report.Removed = fin.Removed;
        report.Retrained = fin.Retrained;
        report.Reused = reused;
        report.Computed = computed;
        report.Seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      }
      if (a->IvfPq > 0)
      {
#ifdef CUTAWAY_HAVE_FAISS
        try
        {
          cw::IvfPqParameters p;
          p.Lists = a->IvfPq;
          p.Threads = a->Jobs;
          cw::BuildFaissIvfPq(cw::ShapeIndex(a->Database), p);
        }
        catch (const std::exception& e)
        {
          throw cw::InputError(a->Database, "", std::string("--ivfpq: ") + e.what());
        }
#else
        throw UsageError("--ivfpq: this cutaway was built without FAISS");
#endif
      }
      if (report.Files == 0 && (!sharded || mpi.Rank() == 0))
      {
        // Folders reached through a symbolic link are not walked (no cycles to guard).
        std::cerr << "cutaway: warning: " << a->Root
                  << ": no model file found (folders behind symbolic links are not followed)\n";
      }
      std::cout << "indexed " << report.Files - report.Failed << " of " << report.Files
                << " models (" << report.Reused << " unchanged, " << report.Computed
                << " described, " << report.Failed << " unreadable, " << report.Removed
                << " removed" << (report.Retrained ? ", basis retrained" : "") << ") in "
                << report.Seconds << " s";
      if (sharded)
      {
        std::cout << " on " << mpi.Size() << " MPI ranks";
      }
      std::cout << " -> " << a->Database << "\n";
      return static_cast<int>(ExitOk);
    } };
}

} // namespace cwcli
