#pragma once
// The definitions of BasicWorld's members, split by job (docs/engine.md):
//   world_setup.inl    particles, walls, model rules, removal, spatial sort
//   world_search.inl   contact search, force slots, bonds
//   world_step.inl     forces, crack log, law of motion, walls, timestep
//   world_queries.inl  counts, energies, unbalanced force, contact views
//   world_state.inl    checkpoints: the whole state saved and loaded
// world.cpp instantiates them once for ModelList; only code that builds a World over another model
// list (a test's toy model) includes this header.

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <concepts>
#include <limits>
#include <numbers>
#include <utility>

#include <fmt/format.h>
#include <omp.h>

#include "core/archive.hpp"
#include "core/error.hpp"
#include "engine/ball_force_loop.hpp"
#include "engine/deterministic_sum.hpp"
#include "engine/models/linear_batch.hpp"  // the models' batched kernels (BatchKernel specialisations)
#include "engine/models/parallel_bond_batch.hpp"
#include "engine/parallel.hpp"
#include "engine/world.hpp"

#include "engine/world_setup.inl"
#include "engine/world_search.inl"
#include "engine/world_step.inl"
#include "engine/world_queries.inl"
#include "engine/world_state.inl"
