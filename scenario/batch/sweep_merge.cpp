// Sharded sweeps (docs/sweeps.md): each shard writes its rows of samples.csv and a
// shard.json; merging reads them back, checks that they are one sweep's shards from one
// build, each once and complete, and gives the results by index, from which the outputs
// are written as for an unsharded run.

#include <charconv>
#include <cmath>
#include <fstream>
#include <map>

#include "quadsim/scenario/config/detail/csv_table.hpp"
#include "quadsim/scenario/run/json_output.hpp"
#include "quadsim/scenario/config/kinds.hpp"
#include "quadsim/scenario/batch/sweep.hpp"

namespace quadsim {

namespace fs = std::filesystem;

void write_shard_manifest(const SweepSpec& spec, const Shard& shard, const std::vector<SampleResult>& results,
                          const fs::path& file) {
  std::uint64_t ran = 0;
  for (const SampleResult& r : results) ran += r.ran ? 1 : 0;
  write_json_file({{"sweep", spec.name},
                   {"spec", spec.file.string()},
                   {"fingerprint", spec.fingerprint},
                   {"samples_per_point", spec.samples},
                   {"build", build_id()},
                   {"shard", shard.index},
                   {"shards", shard.count},
                   {"samples_run", ran},
                   {"complete", shard_complete(results, shard)}},
                  file);
}

namespace {

struct Manifest {
  fs::path dir, spec;
  std::string fingerprint, build;
  std::uint64_t samples_per_point = 0;
  Shard shard;
  bool complete = false;
};

Manifest read_manifest(const fs::path& dir) {
  const fs::path file = dir / "shard.json";
  std::ifstream in(file);
  if (!in) throw MergeError(file.string() + ": not found; is " + dir.string() + " a shard's output (--shard I/N)?");
  try {
    const Json j = Json::parse(in);
    return {dir,
            j.at("spec").get<std::string>(),
            j.at("fingerprint").get<std::string>(),
            j.at("build").get<std::string>(),
            j.at("samples_per_point").get<std::uint64_t>(),
            {j.at("shard").get<std::uint64_t>(), j.at("shards").get<std::uint64_t>()},
            j.at("complete").get<bool>()};
  } catch (const nlohmann::json::exception& e) {
    throw MergeError(file.string() + ": not a shard manifest (" + e.what() + ")");
  }
}

// Every shard of one sweep and build, once, complete: ordered by shard index.
std::vector<Manifest> checked_shards(const std::vector<fs::path>& dirs) {
  std::vector<Manifest> shards;
  for (const fs::path& d : dirs) shards.push_back(read_manifest(d));
  if (shards.empty()) throw MergeError("no shard directories given");
  const Manifest& first = shards.front();
  std::map<std::uint64_t, const Manifest*> by_index;
  for (const Manifest& m : shards) {
    const std::string named = m.dir.string() + " (shard " + m.shard.describe() + ")";
    if (m.fingerprint != first.fingerprint || m.spec != first.spec || m.samples_per_point != first.samples_per_point) {
      throw MergeError(named + " is of another sweep than " + first.dir.string() + ": spec " + m.spec.string() +
                       " (fingerprint " + m.fingerprint + ") against " + first.spec.string() + " (" +
                       first.fingerprint + ")");
    }
    if (m.build != first.build) {
      throw MergeError(named + " was run by another build than " + first.dir.string() + ": '" + m.build + "' against '" +
                       first.build + "'");
    }
    if (m.shard.count != first.shard.count) {
      throw MergeError(named + " is one of " + std::to_string(m.shard.count) + " shards, " + first.dir.string() +
                       " one of " + std::to_string(first.shard.count));
    }
    if (!m.complete) throw MergeError(named + " is incomplete (interrupted); run it again");
    const auto [it, fresh] = by_index.emplace(m.shard.index, &m);
    if (!fresh) throw MergeError("shard " + m.shard.describe() + " is given twice: " + it->second->dir.string() + " and " + m.dir.string());
  }
  for (std::uint64_t i = 0; i < first.shard.count; ++i) {
    if (!by_index.count(i)) throw MergeError("shard " + Shard{i, first.shard.count}.describe() + " is missing");
  }
  std::vector<Manifest> ordered;
  for (const auto& [i, m] : by_index) ordered.push_back(*m);
  return ordered;
}

// One shard's samples.csv into results, every row one of its samples, every one of its
// samples a row.
void read_shard_rows(const SweepSpec& spec, const Manifest& m, std::vector<SampleResult>& results) {
  const fs::path file = m.dir / "samples.csv";
  const csv::Table table(file, "samples file");
  std::uint64_t rows = 0;
  for (std::size_t l = 1; l < table.lines().size(); ++l) {
    const csv::Line& line = table.lines()[l];
    std::vector<std::string> fields;
    for (const csv::Field& f : line.fields) fields.push_back(f.text);
    std::pair<std::uint64_t, SampleResult> row;
    try {
      row = read_sample_row(spec, fields);
    } catch (const std::invalid_argument& e) {
      table.fail(line.number, 1, e.what());
    }
    const std::uint64_t k = row.first;
    if (k >= results.size() || !m.shard.owns(k) || results[k].ran) {
      table.fail(line.number, 1,
                 "sample '" + fields[0] + "' is not one of shard " + m.shard.describe() + "'s, or repeats");
    }
    results[k] = std::move(row.second);
    ++rows;
  }
  const std::uint64_t expected = m.shard.owned_of(spec.sample_count());
  if (rows != expected) {
    throw MergeError(file.string() + ": " + std::to_string(rows) + " samples, but shard " + m.shard.describe() + " has " +
                     std::to_string(expected));
  }
}

}  // namespace

MergedSweep merge_shards(const std::vector<fs::path>& dirs) {
  const std::vector<Manifest> shards = checked_shards(dirs);
  const Manifest& first = shards.front();
  MergedSweep out{load_sweep(first.spec, {1, first.samples_per_point, false}), {}};
  if (out.spec.fingerprint != first.fingerprint) {
    throw MergeError(first.spec.string() + " has changed since the shards ran (fingerprint " + out.spec.fingerprint +
                     ", the shards' " + first.fingerprint + ")");
  }
  out.results.resize(out.spec.sample_count());
  try {
    for (const Manifest& m : shards) read_shard_rows(out.spec, m, out.results);
  } catch (const ScenarioError& e) {
    throw MergeError(e.what());
  }
  return out;
}

}  // namespace quadsim
