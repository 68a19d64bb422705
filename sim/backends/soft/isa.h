#pragma once
// The instruction sets the soft backend's hot loops are compiled for. The default build targets
// baseline x86-64 (SSE2) so that its bits match on every machine; the loops that vectorise are
// also compiled for AVX2 and AVX-512 and chosen at run time for the CPU. Every variant performs the
// same IEEE operations on the same operands in the same order (element-wise, no FMA contraction:
// -ffp-contract=off), so all give the same bits (tests/sim/backends/soft/isa_test.cpp checks it).

namespace rubble::sim::soft {

enum class Isa {
  kSse2,    ///< baseline x86-64: 2 doubles per vector
  kAvx2,    ///< 4 doubles per vector
  kAvx512,  ///< AVX-512F: 8 doubles per vector
};

/// Whether this CPU runs the variant.
bool isaSupported(Isa isa);
/// The widest variant this CPU runs.
Isa bestIsa();
/// "sse2", "avx2", "avx512".
const char* isaName(Isa isa);

}  // namespace rubble::sim::soft
