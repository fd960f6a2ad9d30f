#pragma once
// Pick-freeze designs for variance-based (Sobol') sensitivity indices (Saltelli 2002,
// Saltelli et al. 2010): two independent N × d input matrices A and B, and for each
// input i the matrix A_B^(i), A with column i taken from B. f(A_B^(i)) shares x_i
// with f(B) (first-order index) and every input but x_i with f(A) (total index).
// N base rows cost N (d + 2) evaluations, laid out in blocks of N rows — the layout of
// OpenTURNS' SobolIndicesExperiment (without second order):
//     evaluation e = b N + k  is row k of block b;  b = 0: A,  b = 1: B,  b = 2 + i: A_B^(i).
// Row k of A and of B are the first and the last d coordinates of one 2d-dimensional
// design point (random, LHS or Sobol'), so each base row is one point of one design.

#include <cstddef>
#include <span>

namespace isbs {

struct PickFreezeCell {
    long row;           ///< k, the base row
    std::size_t block;  ///< b: 0 = A, 1 = B, 2 + i = A_B^(i)
};

/// Row and block of evaluation e, 0 ≤ e < N (d + 2): k = e mod N, b = e div N.
/// Throws std::invalid_argument for base_rows < 1 or e < 0.
PickFreezeCell pick_freeze_cell(long evaluation, long base_rows);

/// The inputs of block `block` of one base row: `design_point` holds row k of A then
/// row k of B (2d coordinates); `out` (d coordinates) gets A's row (block 0), B's row
/// (block 1), or A's row with coordinate i from B's (block 2 + i). Throws
/// std::invalid_argument when the sizes disagree or block > d + 1.
void pick_freeze_point(std::span<const double> design_point, std::size_t block, std::span<double> out);

}  // namespace isbs
