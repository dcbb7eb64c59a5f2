#include "run_comparison.hpp"

#include <algorithm>
#include <cstdio>
#include <set>

#include "json_writer.hpp"
#include "softafford/config_error.hpp"

namespace softafford::core {
namespace {

std::string formatNumber(std::optional<double> x, const char* format) {
  if (!x) return "-";
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), format, *x);
  return buffer;
}

std::string groupControllers(const RunComparison& c, int begin, int end) {
  std::set<std::string> names;
  for (int i = begin; i < end; ++i) names.insert(c.runs[i].controller);
  std::string joined;
  for (const auto& n : names) joined += (joined.empty() ? "" : ", ") + n;
  return joined;
}

ConfigError groupError(const char* which, std::size_t size) {
  Diagnostic d;
  d.location.file = "softafford compare";
  d.message = std::string("group ") + which + " has " + std::to_string(size) +
              " run(s): Welch's t-test needs at least 2 runs in each group (A... --vs B...)";
  return ConfigError(d);
}

void writeOptional(JsonWriter& json, const std::string& key, std::optional<double> x) {
  json.key(key);
  json.value(x);
}

}  // namespace

const std::vector<ComparedFigure>& comparedFigures() {
  static const std::vector<ComparedFigure> figures = {
      {"tracking_error_mean", [](const RunRecord& r) { return r.tracking_error_mean; }},
      {"final_loss", [](const RunRecord& r) { return std::optional<double>(r.final_loss); }},
      {"max_strain", [](const RunRecord& r) { return r.max_strain; }},
      {"steps", [](const RunRecord& r) { return std::optional<double>(r.steps); }},
      {"control_ms_mean", [](const RunRecord& r) { return r.control_ms_mean; }},
  };
  return figures;
}

RunComparison compareRuns(const std::vector<std::string>& group_a,
                          const std::vector<std::string>& group_b) {
  RunComparison c;
  c.grouped = !group_b.empty();
  if (c.grouped && group_a.size() < 2) throw groupError("A", group_a.size());
  if (c.grouped && group_b.size() < 2) throw groupError("B", group_b.size());
  std::vector<Diagnostic> errors;  // every bad run directory, not only the first
  for (const auto* group : {&group_a, &group_b})
    for (const auto& dir : *group) {
      try {
        c.runs.push_back(readRunRecord(dir));
      } catch (const ConfigError& e) {
        errors.insert(errors.end(), e.diagnostics().begin(), e.diagnostics().end());
      }
    }
  if (!errors.empty()) throw ConfigError(errors);
  c.group_a_size = static_cast<int>(group_a.size());
  if (!c.grouped) return c;
  for (const auto& figure : comparedFigures()) {
    FigureComparison fc;
    fc.figure = figure.name;
    std::vector<double> a, b;
    for (std::size_t i = 0; i < c.runs.size(); ++i) {
      const std::optional<double> x = figure.get(c.runs[i]);
      if (!x) {
        if (fc.missing_in.empty()) fc.missing_in = c.runs[i].dir;
        continue;
      }
      (static_cast<int>(i) < c.group_a_size ? a : b).push_back(*x);
    }
    if (fc.missing_in.empty()) fc.result = welchTest(a, b);
    c.figures.push_back(fc);
  }
  return c;
}

std::string comparisonText(const RunComparison& c) {
  std::size_t dir_width = 3, controller_width = 10, converged_width = 9;
  std::vector<std::string> converged;
  for (const auto& r : c.runs) {
    converged.push_back((r.converged ? "yes (" : "no (") + r.stop_reason + ")");
    dir_width = std::max(dir_width, r.dir.size());
    controller_width = std::max(controller_width, r.controller.size());
    converged_width = std::max(converged_width, converged.back().size());
  }
  std::string out;
  char line[1024];
  auto row = [&](const std::string& group, const std::string& dir, const std::string& controller,
                 const std::string& conv, const std::string& steps, const std::string& loss,
                 const std::string& strain, const std::string& tracking,
                 const std::string& control_ms) {
    std::snprintf(line, sizeof(line), "%s%-*s  %-*s  %-*s  %6s  %11s  %10s  %11s  %10s\n",
                  group.c_str(), static_cast<int>(dir_width), dir.c_str(),
                  static_cast<int>(controller_width), controller.c_str(),
                  static_cast<int>(converged_width), conv.c_str(), steps.c_str(), loss.c_str(),
                  strain.c_str(), tracking.c_str(), control_ms.c_str());
    out += line;
  };
  row(c.grouped ? "   " : "", "run", "controller", "converged", "steps", "final loss", "max strain",
      "track. err", "control ms");
  for (std::size_t i = 0; i < c.runs.size(); ++i) {
    const RunRecord& r = c.runs[i];
    const std::string group =
        !c.grouped ? "" : (static_cast<int>(i) < c.group_a_size ? "A  " : "B  ");
    row(group, r.dir, r.controller, converged[i], std::to_string(r.steps),
        formatNumber(r.final_loss, "%.4g"), formatNumber(r.max_strain, "%.4f"),
        formatNumber(r.tracking_error_mean, "%.4g"), formatNumber(r.control_ms_mean, "%.4g"));
  }
  if (!c.grouped) return out;
  const int n = static_cast<int>(c.runs.size());
  std::snprintf(line, sizeof(line),
                "\nWelch's t-test, two-sided: A (%d runs: %s) vs B (%d runs: %s)\n", c.group_a_size,
                groupControllers(c, 0, c.group_a_size).c_str(), n - c.group_a_size,
                groupControllers(c, c.group_a_size, n).c_str());
  out += line;
  std::snprintf(line, sizeof(line), "%-20s %11s %11s %11s %11s %9s %8s %10s\n", "figure", "mean A",
                "sd A", "mean B", "sd B", "t", "df", "p");
  out += line;
  for (const auto& f : c.figures) {
    if (!f.result) {
      std::snprintf(line, sizeof(line), "%-20s not compared: %s does not record it\n",
                    f.figure.c_str(), f.missing_in.c_str());
    } else {
      const WelchResult& w = *f.result;
      std::snprintf(
          line, sizeof(line), "%-20s %11.4g %11.4g %11.4g %11.4g %9s %8s %10s%s\n",
          f.figure.c_str(), w.mean_a, w.sd_a, w.mean_b, w.sd_b, formatNumber(w.t, "%.4g").c_str(),
          formatNumber(w.degrees_of_freedom, "%.3g").c_str(), formatNumber(w.p, "%.3g").c_str(),
          w.note.empty() ? "" : ("  (" + w.note + ")").c_str());
    }
    out += line;
  }
  return out;
}

std::string comparisonJson(const RunComparison& c) {
  JsonWriter json;
  json.beginObject();
  json.key("runs").beginArray();
  for (std::size_t i = 0; i < c.runs.size(); ++i) {
    const RunRecord& r = c.runs[i];
    json.beginObject();
    json.field("dir", r.dir);
    if (c.grouped) json.field("group", static_cast<int>(i) < c.group_a_size ? "A" : "B");
    json.field("name", r.name).field("controller", r.controller);
    json.field("converged", r.converged).field("stop_reason", r.stop_reason);
    json.field("steps", r.steps).field("final_loss", r.final_loss);
    writeOptional(json, "max_strain", r.max_strain);
    json.field("strain_measure", r.strain_measure);
    writeOptional(json, "strain_limit", r.strain_limit);
    writeOptional(json, "tracking_error_mean", r.tracking_error_mean);
    json.key("tracking_error_steps");
    if (r.tracking_error_steps)
      json.value(*r.tracking_error_steps);
    else
      json.null();
    writeOptional(json, "control_ms_mean", r.control_ms_mean);
    json.key("controller_metrics").beginObject();
    for (const auto& [name, m] : r.controller_metrics) {
      json.key(name).beginObject();
      writeOptional(json, "mean", m.mean);
      writeOptional(json, "max", m.max);
      writeOptional(json, "sum", m.sum);
      json.endObject();
    }
    json.endObject();
    json.endObject();
  }
  json.endArray();
  if (c.grouped) {
    const int n = static_cast<int>(c.runs.size());
    json.key("groups").beginObject();
    for (const auto& [label, begin, end] :
         {std::tuple{"A", 0, c.group_a_size}, std::tuple{"B", c.group_a_size, n}}) {
      json.key(label).beginObject();
      json.key("runs").beginArray();
      for (int i = begin; i < end; ++i) json.value(c.runs[i].dir);
      json.endArray();
      json.field("controllers", groupControllers(c, begin, end));
      json.endObject();
    }
    json.endObject();
    json.key("welch").beginObject();
    for (const auto& f : c.figures) {
      json.key(f.figure).beginObject();
      if (!f.result) {
        json.field("missing_in", f.missing_in);
      } else {
        const WelchResult& w = *f.result;
        json.field("n_a", w.n_a).field("n_b", w.n_b);
        json.field("mean_a", w.mean_a).field("sd_a", w.sd_a);
        json.field("mean_b", w.mean_b).field("sd_b", w.sd_b);
        writeOptional(json, "t", w.t);
        writeOptional(json, "df", w.degrees_of_freedom);
        writeOptional(json, "p", w.p);
        if (!w.note.empty()) json.field("note", w.note);
      }
      json.endObject();
    }
    json.endObject();
  }
  json.endObject();
  return json.str() + "\n";
}

}  // namespace softafford::core
