// `softafford sweep`: the affordance validation of the paper's Fig. 12. Every combination of
// the ranking is run in closed loop (`softafford run` with contacts set to it, in a child
// process each, --jobs at a time), and the plant's final total strain energy is compared with
// the estimated affordance.
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <thread>

#include "command_support.hpp"
#include "commands.hpp"
#include "json_writer.hpp"
#include "manipulability_sets_output.hpp"
#include "pipeline.hpp"
#include "run_logger.hpp"
#include "run_outputs.hpp"
#include "sweep_statistics.hpp"
#include "sweep_table.hpp"
#include "yaml-cpp/yaml.h"

extern char** environ;

namespace softafford::cli {
namespace {

namespace fs = std::filesystem;

constexpr const char* kSweepHelp =
    "usage: softafford sweep CONFIG [options]\n"
    "  --out DIR            output directory (default: a fresh runs/<name>-sweep-<time>)\n"
    "  --jobs N             runs at a time, each in its own process (default 1)\n"
    "  --set KEY=VALUE      override a value of every run (as for `run`)\n"
    "  --plugin-path DIR    search DIR for plugins first (repeatable)\n"
    "Ranks the combinations of affordance.candidates (as `softafford affordance`), then runs\n"
    "the pipeline once per combination with `contacts` set to it (DIR/runs/<nodes>/) until its\n"
    "stop criteria hold or max_steps, and records the world's final total strain energy.\n"
    "Writes DIR/sweep.csv (contacts, affordance, converged, steps, final_total_strain), one row\n"
    "per finished run, and DIR/summary.json: n (converged runs), spearman_rho and spearman_p of\n"
    "affordance against final_total_strain over them, fit_a, fit_b and fit_rmse of the fit\n"
    "strain = a / affordance + b; with a metric that has them, DIR/manipulability_sets.json\n"
    "of the best combination (as `softafford affordance`). Resumes from an existing\n"
    "DIR/sweep.csv. Exit status 0,\n"
    "2 configuration error, 3 runtime fault, 130 interrupted.\n";

std::atomic<bool> g_stop{false};
void onSignal(int) {
  g_stop = true;
}

std::string nodesText(const NodeList& nodes, const char* separator) {
  std::string out;
  for (std::size_t k = 0; k < nodes.size(); ++k)
    out += (k ? separator : "") + std::to_string(nodes[k]);
  return out;
}

std::string selfExecutable(const char* argv0) {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string(argv0) : self.string();
}

/// Runs one child `softafford run`, its output to DIR/cli.log; returns its exit status.
int runChild(const std::vector<std::string>& args, const std::string& log) {
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  pid_t pid = 0;
  const int error = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (error != 0) throw RuntimeFault("sweep: cannot start " + args[0]);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) throw RuntimeFault("sweep: waitpid failed");
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

struct Job {
  NodeList nodes;
  double affordance = 0.0;
};

void writeSweepSummary(const core::Pipeline& p, const std::vector<core::SweepRow>& rows,
                       std::size_t total, const std::string& dir) {
  std::vector<double> affordance, strain;
  int converged = 0;
  for (const core::SweepRow& r : rows) {
    if (!r.converged) continue;
    ++converged;
    if (!r.final_total_strain) continue;
    affordance.push_back(r.affordance);
    strain.push_back(*r.final_total_strain);
  }
  const core::SweepStatistics s = core::sweepStatistics(affordance, strain);
  core::JsonWriter json;
  json.beginObject();
  json.field("name", p.name);
  json.field("combinations", static_cast<long long>(total));
  json.field("runs", static_cast<long long>(rows.size()));
  json.field("converged", converged);
  json.field("n", s.n);
  json.field("spearman_rho", s.spearman_rho).field("spearman_p", s.spearman_p);
  json.field("fit_a", s.fit_a).field("fit_b", s.fit_b).field("fit_rmse", s.fit_rmse);
  json.field("strain_unit", p.dimension == 2 ? "m^2" : "m^3");
  json.endObject();
  std::ofstream out(fs::path(dir) / "summary.json");
  out << json.str() << "\n";
  if (!out) throw RuntimeFault("cannot write " + (fs::path(dir) / "summary.json").string());
  std::printf(
      "%s: %zu of %zu runs, %d converged; Spearman rho %.4f (p %.3g) over n = %d, "
      "fit rmse %.3g\n",
      p.name.c_str(), rows.size(), total, converged, s.spearman_rho, s.spearman_p, s.n, s.fit_rmse);
}

}  // namespace

int commandSweep(int argc, char** argv) {
  return guarded(kSweepHelp, [&] {
    const Arguments args =
        parseArguments(argc, argv, 2, {"--out", "--jobs", "--set", "--plugin-path", "--verbose"});
    if (args.help) return std::fputs(kSweepHelp, stdout), 0;
    if (args.positional.size() != 1)
      throw UsageError(args.positional.empty() ? "missing CONFIG" : "expected one CONFIG");
    const std::string& file = args.positional[0];
    core::RunLogger logger(args.verbose);
    core::PluginRegistry registry(core::PluginRegistry::defaultSearchPath(args.plugin_paths),
                                  logger);
    auto pipeline =
        core::buildPipeline(core::loadPipelineConfig(file, args.overrides, registry), registry);
    core::Pipeline& p = *pipeline;
    if (!p.affordance_plan)
      throw p.config.root.error(
          "`softafford sweep` needs an `affordance:` section with `candidates`", "pipeline");
    const core::AffordanceRanking ranking =
        p.contact_choice ? *p.contact_choice : core::rankCombinations(p, *p.affordance_plan);

    const std::string dir =
        args.out_dir ? *args.out_dir : core::freshRunDirectory(p.name + "-sweep");
    fs::create_directories(fs::path(dir) / "runs");
    if (!ranking.ranked.empty())
      core::writeManipulabilitySets(p, *p.affordance_plan, ranking,
                                    {{ranking.ranked.front().nodes, "best"}}, dir);
    const std::string table = (fs::path(dir) / "sweep.csv").string();
    std::vector<core::SweepRow> rows = core::readSweepTable(table);
    std::map<std::string, bool> done;
    for (const core::SweepRow& r : rows) done[r.contacts] = true;
    std::vector<Job> jobs;
    for (const core::RankedCombination& c : ranking.ranked)
      if (!done.count(nodesText(c.nodes, " "))) jobs.push_back({c.nodes, c.score.score});
    const std::size_t total = ranking.ranked.size();
    std::printf("%s: %zu combinations, %zu done, %zu to run with %d job%s\n", p.name.c_str(), total,
                rows.size(), jobs.size(), args.jobs, args.jobs == 1 ? "" : "s");
    std::fflush(stdout);

    const std::string self = selfExecutable(argv[0]);
    std::vector<std::string> base = {self, "run", fs::absolute(file).string()};
    for (const std::string& o : args.overrides) base.insert(base.end(), {"--set", o});
    for (const std::string& d : args.plugin_paths) base.insert(base.end(), {"--plugin-path", d});
    base.insert(base.end(), {"--set", "output.log=false"});

    std::atomic<std::size_t> next{0};
    std::mutex mutex;
    std::string fatal;
    std::size_t finished = 0;
    const bool terminal = isatty(fileno(stderr));
    const auto t0 = std::chrono::steady_clock::now();
    g_stop = false;
    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
    auto worker = [&] {
      for (std::size_t k; !g_stop && (k = next++) < jobs.size();) {
        const Job& job = jobs[k];
        const std::string name = nodesText(job.nodes, "_");
        const fs::path run_dir = fs::path(dir) / "runs" / name;
        fs::create_directories(run_dir);
        std::vector<std::string> child = base;
        child.insert(child.end(), {"--set", "contacts=[" + nodesText(job.nodes, ", ") + "]",
                                   "--out", run_dir.string()});
        const int status = runChild(child, (run_dir / "cli.log").string());
        std::lock_guard<std::mutex> lock(mutex);
        if (status == 130 || status == 143 || g_stop) {
          g_stop = true;
          continue;
        }
        if (status != 0 && status != 1 && status != 3) {
          fatal = "run " + name + " failed with exit status " + std::to_string(status) + ", see " +
                  (run_dir / "cli.log").string();
          g_stop = true;
          continue;
        }
        core::SweepRow row;
        row.contacts = nodesText(job.nodes, " ");
        row.affordance = job.affordance;
        const fs::path summary = run_dir / "summary.json";
        if (fs::exists(summary)) {
          const YAML::Node s = YAML::LoadFile(summary.string());
          row.converged = s["converged"].as<bool>(false);
          row.steps = s["steps"].as<int>(0);
          if (s["final_total_strain"] && !s["final_total_strain"].IsNull())
            row.final_total_strain = s["final_total_strain"].as<double>();
        }
        core::appendSweepRow(table, row);
        rows.push_back(row);
        ++finished;
        const double elapsed =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const double rate = finished / elapsed;
        const double eta = (jobs.size() - finished) / rate;
        if (terminal) {
          std::fprintf(stderr, "\r  %zu/%zu done, %.2f runs/s, ETA %.0f s   ", rows.size(), total,
                       rate, eta);
        } else if (finished % 25 == 0 || finished == jobs.size()) {
          std::fprintf(stderr, "  %zu/%zu done, %.2f runs/s, ETA %.0f s\n", rows.size(), total,
                       rate, eta);
        }
      }
    };
    std::vector<std::thread> threads;
    for (int j = 0; j < args.jobs; ++j) threads.emplace_back(worker);
    for (std::thread& t : threads) t.join();
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
    if (terminal) std::fprintf(stderr, "\n");
    if (!fatal.empty()) throw RuntimeFault("sweep: " + fatal);
    writeSweepSummary(p, rows, total, dir);
    std::printf("  outputs: %s\n", dir.c_str());
    return g_stop ? 130 : 0;
  });
}

}  // namespace softafford::cli
