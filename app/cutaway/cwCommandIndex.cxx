// `cutaway index DIR -o DB [--labels labels.csv] [--jobs N] [--dimensions K] [--retrain]
//  [--no-thumbnails] [--quiet]`: builds or updates the shape index of every model under DIR
// (Funkhouser et al. 2004, section 7.3: keywords, SSD and D2 descriptors, a 160x120 thumbnail
// per model). Incremental and resumable: only new or changed files (size, mtime) are read,
// and an interrupted run (Ctrl-C, kill, crash) keeps what it finished and never leaves the
// database unreadable. Format: filters/shape_search/README.md.
#include "cwCli.h"

#include "cwAtomicFile.h"
#include "cwModelRenderer.h"
#include "cwShapeIndex.h"

#include <csignal>
#include <cstdio>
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
} // namespace

Command RegisterIndex(CLI::App& app)
{
  struct Args
  {
    std::string Root, Database, Labels;
    int Jobs = 1, Dimensions = 100;
    bool Retrain = false, NoThumbnails = false, Quiet = false;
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
  sub->add_flag("--retrain", a->Retrain, "Retrain the PCA basis even if the old one still fits");
  sub->add_flag("--no-thumbnails", a->NoThumbnails, "Do not render thumbnails");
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
      const bool tty = ::isatty(2) != 0;
      int lastPercent = -1;
      std::string lastStage;
      o.Progress = [&](const cw::ShapeIndexProgress& p)
      {
        if (!a->Quiet && p.Total > 0)
        {
          const int percent = static_cast<int>(100 * p.Done / p.Total);
          if (tty)
          {
            const int bar = percent / 4;
            std::fprintf(stderr, "\r%-8s [%.*s%*s] %3d%% %zu/%zu", p.Stage.c_str(), bar,
              "#########################", 25 - bar, "", percent, p.Done, p.Total);
            if (p.Done == p.Total)
            {
              std::fputc('\n', stderr);
            }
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
      // Ctrl-C stops after the model in hand: its record is written, the catalog untouched.
      auto previous = std::signal(SIGINT, OnInterrupt);
      cw::ShapeIndexReport report;
      try
      {
        report = cw::BuildShapeIndex(o);
      }
      catch (const std::runtime_error& e)
      {
        std::signal(SIGINT, previous);
        if (dynamic_cast<const cw::WriteError*>(&e))
        {
          throw;
        }
        throw cw::InputError(a->Database, "", e.what());
      }
      std::signal(SIGINT, previous);
      if (!a->Quiet)
      {
        for (const auto& w : report.Warnings)
        {
          std::cerr << "cutaway: warning: " << w << "\n";
        }
      }
      if (report.Cancelled)
      {
        std::cerr << "cutaway: interrupted: " << report.Computed
                  << " models were described and kept; run the same command again to finish\n";
        return 130;
      }
      std::cout << "indexed " << report.Files - report.Failed << " of " << report.Files
                << " models (" << report.Reused << " unchanged, " << report.Computed
                << " described, " << report.Failed << " unreadable, " << report.Removed
                << " removed" << (report.Retrained ? ", basis retrained" : "") << ") in "
                << report.Seconds << " s -> " << a->Database << "\n";
      return static_cast<int>(ExitOk);
    } };
}

} // namespace cwcli
