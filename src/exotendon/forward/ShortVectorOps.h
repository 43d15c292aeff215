#pragma once
/// @file
/// CVODE's most called vector operations for the short state vectors of a forward stride.
///
/// A stride's forward model has one to four states, so each of CVODE's vector operations works on
/// a handful of numbers and its cost is the calls: the generic N_VLinearSum dispatches to
/// N_VLinearSum_Serial, which sorts out its special cases and calls a helper for the loop (≈ 125
/// instructions for one element). installShortVectorOps() replaces, in the operations table of a
/// serial vector (and so of every vector CVODE clones from it), the linear sum, scaling, weighted
/// RMS norm and the fused linear combination and scale-add by single functions that do the same
/// arithmetic, element for element and case for case, as the serial implementation: the same
/// special cases (a = ±1, b = ±1, a = ±b, aliasing of the result with an operand) give the same
/// expressions, so the results are the same bits (tests/forward_short_vector_ops_test.cpp checks
/// every case against N_V*_Serial).

// SUNDIALS' N_Vector is a pointer to this struct; declared here so that the header needs no
// SUNDIALS headers (the installed package does not expose them).
struct _generic_N_Vector;

namespace exotendon {

/// Installs the short-vector operations in `v`'s operations table (a serial vector whose fused
/// operations are enabled; vectors cloned from it afterwards share them). Throws NumericalError
/// if `v` is not a serial vector.
void installShortVectorOps(_generic_N_Vector* v);

}  // namespace exotendon
