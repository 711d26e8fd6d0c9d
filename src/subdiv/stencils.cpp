// Sparse stencil rows: built from OpenSubdiv's stencil tables, composed in double, flattened to float CSR.
#include <algorithm>
#include <cstdint>
#include <memory>
#include <string>

#include "subdiv/subdiv_internal.h"

namespace dermis::subdiv {

void StencilRow::AddWithWeight(const StencilRow& source, double weight) {
  // Merge two sorted rows through a scratch buffer reused across calls (this runs once per mask weight).
  thread_local std::vector<Entry> merged;
  merged.clear();
  merged.reserve(entries.size() + source.entries.size());
  auto mine = entries.begin();
  for (const Entry& theirs : source.entries) {
    for (; mine != entries.end() && mine->index < theirs.index; ++mine) merged.push_back(*mine);
    if (mine != entries.end() && mine->index == theirs.index) {
      merged.push_back({theirs.index, mine->weight + weight * theirs.weight});
      ++mine;
    } else {
      merged.push_back({theirs.index, weight * theirs.weight});
    }
  }
  merged.insert(merged.end(), mine, entries.end());
  entries.assign(merged.begin(), merged.end());
}

void StencilRow::add(uint32_t index, double weight) {
  const auto at = std::lower_bound(entries.begin(), entries.end(), index,
                                   [](const Entry& entry, uint32_t i) { return entry.index < i; });
  if (at != entries.end() && at->index == index) {
    at->weight += weight;
  } else {
    entries.insert(at, {index, weight});
  }
}

StencilRows rowsOf(const Far::StencilTableReal<double>& table) {
  StencilRows rows(size_t(table.GetNumStencils()));
  const std::vector<int>& sizes = table.GetSizes();
  const std::vector<Far::Index>& offsets = table.GetOffsets();
  const std::vector<Far::Index>& indices = table.GetControlIndices();
  const std::vector<double>& weights = table.GetWeights();
  for (size_t i = 0; i < rows.size(); ++i) {
    for (int k = offsets[i]; k < offsets[i] + sizes[i]; ++k) rows[i].add(uint32_t(indices[k]), weights[k]);
  }
  return rows;
}

StencilRows levelPointRows(const Far::TopologyRefiner& refiner,
                           Far::StencilTableFactoryReal<double>::Mode mode) {
  Far::StencilTableFactoryReal<double>::Options options;
  options.interpolationMode = mode;
  options.generateOffsets = true;
  // Only the last level, each stencil expressed directly over the control values.
  options.generateIntermediateLevels = false;
  options.factorizeIntermediateLevels = true;
  options.maxLevel = unsigned(refiner.GetMaxLevel());
  options.fvarChannel = 0;
  std::unique_ptr<const Far::StencilTableReal<double>> table(
      Far::StencilTableFactoryReal<double>::Create(refiner, options));
  return rowsOf(*table);
}

StencilRows identityRows(size_t count) {
  StencilRows rows(count);
  for (size_t i = 0; i < count; ++i) rows[i].add(uint32_t(i), 1.0);
  return rows;
}

Result<StencilTable> toCsr(StencilRows rows) {
  StencilTable table;
  size_t total = 0;
  for (StencilRow& row : rows) {
    // Limit tangent masks pad with zero weights; a zero costs the GPU a fetch and adds nothing.
    std::erase_if(row.entries, [](const StencilRow::Entry& entry) { return entry.weight == 0.0; });
    total += row.entries.size();
  }
  if (total > UINT32_MAX)
    return makeError(
        ErrorCode::OutOfMemory, MessageId::SubdivLevel,
        "stencil table has " + std::to_string(total) + " entries, more than 32-bit offsets can address");
  table.offsets.reserve(rows.size() + 1);
  table.indices.reserve(total);
  table.weights.reserve(total);
  for (const StencilRow& row : rows) {
    for (const StencilRow::Entry& entry : row.entries) {
      table.indices.push_back(entry.index);
      table.weights.push_back(float(entry.weight));
    }
    table.offsets.push_back(uint32_t(table.indices.size()));
  }
  return table;
}

}  // namespace dermis::subdiv
