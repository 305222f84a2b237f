// Shards: a sweep's points split over independent runs (Slurm array tasks,
// GNU parallel jobs, machines), and their tables merged back. Shard K of N
// runs the points [floor(K P / N), floor((K + 1) P / N)) of P; the shards'
// tables, merged, are byte for byte the table of the whole sweep (a point is a
// pure function of the scenario, the sweep and its index: sweep.hpp).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "adrc/studies/result_table.hpp"

namespace adrc::studies {

struct Shard {
  std::size_t index = 0, count = 1;  // K, N: 0 <= K < N
};

inline constexpr std::size_t kMaxShards = 1ull << 32;

// "K/N" (K from 0, as SLURM_ARRAY_TASK_ID with --array=0-(N-1)); a TableError
// naming the option and the token otherwise.
Shard parse_shard(std::string_view k_slash_n);

// The points [first, last) of shard s of a sweep of `points` points.
std::pair<std::size_t, std::size_t> shard_range(std::size_t points, const Shard& s);

// The tables of the shards of one sweep, in any order, as one table in point
// order. Every table must have the same columns and, in JSON, the same meta
// but for its range (scenario, source, axes, combine, points, and the shard
// count "shards", which the merged table drops); their point
// ranges must not overlap and, with meta, must cover [0, points) (a
// TableError naming the sources and the missing or repeated points
// otherwise). A CSV has no meta: its range is that of its "point" column, and
// the ranges must be contiguous from point 0; a missing last shard cannot be
// seen in CSV unless `points` is given (0: unknown).
ResultTable merge_tables(const std::vector<ResultTable>& tables, const std::vector<std::string>& sources,
                         std::size_t points = 0);

}  // namespace adrc::studies
