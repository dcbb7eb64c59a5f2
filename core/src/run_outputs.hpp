// The files a run leaves behind: config.resolved.yaml and summary.json.
#pragma once

#include <string>

#include "pipeline.hpp"
#include "run_loop.hpp"

namespace softafford::core {

/// "0.1.0 (abc123def456)"
std::string versionString();
/// A fresh directory runs/<name>-<UTC timestamp>[-N] under the current directory.
std::string freshRunDirectory(const std::string& name);
/// Writes DIR/config.resolved.yaml: the pipeline with every default filled in.
void writeResolvedConfig(const PipelineConfig& config, const std::string& dir);
/// The summary.json document.
std::string summaryJson(const Pipeline& pipeline, const RunResult& result);
void writeSummary(const Pipeline& pipeline, const RunResult& result, const std::string& dir);

}  // namespace softafford::core
