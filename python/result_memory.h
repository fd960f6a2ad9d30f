#pragma once
// Whether the arrays a call is about to make fit in memory, asked before anything is
// allocated or looped over: numpy.broadcast_to([[5600.]], (2**40, 1)) is 8 bytes that
// stand for 2**40 rows, and its results would need 8.8 TB.

namespace isbs::python {

/// InputError (ValueError) "values: N rows need X GB of memory (…) and there are Y GB
/// (…)" when `rows` × `doubles_per_row` float64 exceed the memory this process may use
/// (available_memory: the machine's, ulimit -v or the cgroup's limit, the least).
/// `what_a_row_holds` says what the doubles of a row are.
void check_fits_in_memory(double rows, double doubles_per_row, const char* what_a_row_holds);

}  // namespace isbs::python
