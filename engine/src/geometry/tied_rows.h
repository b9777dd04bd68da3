#pragma once
// Rows of the tied matrix (planar_quads.h) built in parallel: each row's length first, then every
// row written at its place, so the result equals the serial RowTie's entry for entry and no second
// copy of the rows is held.
#include <cstddef>
#include <exception>
#include <span>
#include <vector>

#include "hypan/engine/geometry/planar_quads.h"

namespace hypan::engine {

// Appends tied rows rows[0..) of an n-unknown system to cols and values, and each row's end to
// offsets, which ends with cols.size() on entry; row_of(r) gives untied row r (columns ascending)
// and is called concurrently.
template <class Scalar, class RowOf, class Cols, class Values>
void AppendTiedRows(const PlanarQuads& quads, std::size_t n, std::span<const int> rows, const RowOf& row_of, Cols& cols,
                    Values& values, std::vector<std::size_t>& offsets) {
  const std::size_t m = rows.size(), first = offsets.size();
  offsets.resize(first + m);
  const auto rows_size = static_cast<std::ptrdiff_t>(m);
  // An exception may not leave an OpenMP region: the first (an allocation failure) is rethrown after.
  std::exception_ptr failure;
  const auto each_row = [&](auto&& body) {
#pragma omp parallel
    {
      try {
        RowTie<Scalar> tie(quads, n);
#pragma omp for schedule(static)
        for (std::ptrdiff_t k = 0; k < rows_size; ++k) body(tie, static_cast<std::size_t>(k));
      } catch (...) {
#pragma omp critical(hypan_tied_rows_failure)
        if (!failure) failure = std::current_exception();
      }
    }
    if (failure) std::rethrow_exception(failure);
  };
  each_row([&](RowTie<Scalar>& tie, std::size_t k) {
    offsets[first + k] = tie.Length(static_cast<std::size_t>(rows[k]), row_of);
  });
  std::size_t end = cols.size();
  for (std::size_t k = 0; k < m; ++k) end = offsets[first + k] += end;
  cols.resize(end);
  values.resize(end);
  each_row([&](RowTie<Scalar>& tie, std::size_t k) {
    const std::size_t at = offsets[first + k - 1];
    tie.Write(static_cast<std::size_t>(rows[k]), row_of, cols.data() + at, values.data() + at);
  });
}

}  // namespace hypan::engine
