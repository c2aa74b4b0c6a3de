#pragma once
// Every entry of a network's analytic implicit Jacobian against central differences of its
// implicit right-hand side, column by column.
#include "blast/gas/ChamberNetwork.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <span>
#include <vector>

namespace blast::gas::testing {

// `relativeTolerance` of the column's largest entry (the PCHIP table of Phi has a slope error below
// 1e-4 relative: 1e-4 for tabulated conduits), plus a floor for entries that vanish analytically
// (an ideal gas's pressure does not depend on m at fixed U): a derivative that would move f by 1e-6
// of itself when y doubles. Central differences with h = 1e-6 y: truncation ~1e-12, round-off
// ~1e-10 of the column's scale.
inline void checkJacobian(const ChamberNetwork &net, std::span<const double> state,
                          double relativeTolerance) {
  const std::vector<double> y(state.begin(), state.end());
  const SparsePattern &pattern = net.jacobianPattern();
  std::vector<double> values(pattern.rowIndex.size());
  net.implicitJacobian(0.0, y, values);
  const std::size_t n = y.size();
  std::vector<double> plus(n), minus(n);
  for (std::size_t column = 0; column < n; ++column) {
    auto yp = y;
    auto ym = y;
    const double h = 1e-6 * std::max(std::fabs(y[column]), 1e-6);
    yp[column] += h;
    ym[column] -= h;
    net.implicitRhs(0.0, yp, plus);
    net.implicitRhs(0.0, ym, minus);
    std::vector<double> fd(n), analytic(n, 0.0);
    double columnScale = 0.0;
    for (std::size_t row = 0; row < n; ++row) {
      fd[row] = (plus[row] - minus[row]) / (2.0 * h);
      columnScale = std::max(columnScale, std::fabs(fd[row]));
    }
    for (auto p = pattern.columnStart[column]; p < pattern.columnStart[column + 1]; ++p) {
      analytic[static_cast<std::size_t>(pattern.rowIndex[static_cast<std::size_t>(p)])] =
          values[static_cast<std::size_t>(p)];
    }
    for (std::size_t row = 0; row < n; ++row) {
      const double floor =
          1e-6 * std::fabs(0.5 * (plus[row] + minus[row])) / std::max(std::fabs(y[column]), 1e-30);
      INFO("row " << row << " column " << column << " analytic " << analytic[row] << " fd " << fd[row]);
      CHECK(std::fabs(analytic[row] - fd[row]) <= relativeTolerance * columnScale + floor);
    }
  }
}

} // namespace blast::gas::testing
