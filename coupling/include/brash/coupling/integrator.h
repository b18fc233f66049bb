#pragma once
// The time integrators of the full shell model (docs/design/PHYSICS.md §2): Newmark's average
// acceleration, HHT-α, central differences.
namespace brash::coupling {

enum class Integrator { newmark, hht, central };

}  // namespace brash::coupling
