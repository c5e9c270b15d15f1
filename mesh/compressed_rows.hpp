#pragma once
// Compressed rows from (row, value) pairs: row r's values are values[offsets[r] .. offsets[r + 1]),
// in their order of appearance among the pairs (a stable counting sort).
#include <utility>
#include <vector>

namespace capsflow {

inline void compress_rows(const std::vector<std::pair<int, int>>& pairs, int rows,
                          std::vector<int>& offsets, std::vector<int>& values) {
  offsets.assign(rows + 1, 0);
  for (const auto& [r, v] : pairs) ++offsets[r + 1];
  for (int r = 0; r < rows; ++r) offsets[r + 1] += offsets[r];
  values.assign(pairs.size(), 0);
  std::vector<int> fill(offsets.begin(), offsets.end() - 1);
  for (const auto& [r, v] : pairs) values[fill[r]++] = v;
}

}  // namespace capsflow
