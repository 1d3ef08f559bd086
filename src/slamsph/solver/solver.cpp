#include "slamsph/solver/solver.hpp"

#include "slamsph/solver/chunk_runs.hpp"
#include "slamsph/solver/fluid_pairs.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <optional>

namespace slamsph {

namespace {

// The chunk of the per-particle passes shared out among the threads (for_each_chunk_of_particles):
// about 100 chunks at the bench's 195 k particles
constexpr std::size_t particle_chunk = 2048;

// own_only where every candidate in the ranges has the phase `own` (of the cell whose stencil they
// are), else any.
CandidatePhases phases_of_candidates(const std::vector<Phase>& phase, Phase own,
                                     const CandidateRange* ranges, int range_count) {
  static_assert(sizeof(Phase) == 1, "eight phases to a 64-bit word");
  // nonzero once a candidate of another phase is seen (no branch per candidate): eight phases
  // at a time against eight copies of `own`, then the range's last ones one by one
  const std::uint64_t own_byte = static_cast<std::uint8_t>(own);
  const std::uint64_t own_eight = own_byte * 0x0101010101010101ull;
  std::uint64_t other = 0;
  for (int range = 0; range < range_count; ++range) {
    std::uint32_t b = ranges[range].begin;
    for (; b + 8 <= ranges[range].end; b += 8) {
      std::uint64_t eight;
      std::memcpy(&eight, phase.data() + b, sizeof eight);
      other |= eight ^ own_eight;
    }
    for (; b < ranges[range].end; ++b)
      other |= static_cast<std::uint8_t>(phase[b]) ^ own_byte;
  }
  return other == 0 ? CandidatePhases::own_only : CandidatePhases::any;
}

} // namespace

#pragma omp declare reduction(lowest:StateFaults                                                   \
                              : omp_out.merge(omp_in)) initializer(omp_priv = omp_orig)

SolverSettings<2> solver_settings(const Case& c) {
  SolverSettings<2> s;
  s.smoothing_length = c.smoothing_length();
  s.alpha = c.alpha;
  s.epsilon = c.epsilon;
  s.viscosity_approaching_only = c.viscosity == "approaching";
  s.single_precision_pairs = c.pair_precision == "float";
  s.symmetric_pairs = c.pair_sum == "symmetric";
  s.air_wall_viscosity = c.air_wall_viscosity;
  s.water_wall_viscosity = c.water_wall_viscosity;
  s.boundary = {c.boundary_coefficient, c.smoothing_length(), c.r_min_over_h * c.smoothing_length(),
                c.wall_core_radius * c.boundary_spacing(), c.wall_core_coefficient};
  // V_k of the background term (docs/method.md C22); P_bg itself is the phases' (PhaseConstants)
  s.boundary.carried_volume =
      wall_carried_volume(WendlandC2<2>(c.smoothing_length()), c.dp, c.boundary_spacing(),
                          c.wall_layer_offset * c.dp, c.tank_layers);
  s.gravity = {0.0, -c.gravity};
  s.cfl = c.cfl;
  s.acceleration_factor = c.acceleration_factor;
  s.start_time = -c.settle_time;
  s.release_time = 0.0;
  s.damping_end_time =
      std::min(-c.settle_time + c.damping_time, 0.0); // damping only while settling
  s.damping_rate = c.damping_rate;
  s.min_solid_distance = c.min_solid_distance * c.boundary_spacing();
  s.viscosity_switch = c.viscosity_switch == "morris_monaghan";
  s.alpha_min = c.alpha_min;
  s.switch_decay = c.switch_decay;
  return s;
}

template <int Dim>
Solver<Dim>::Solver(Scene<Dim> scene, const SolverSettings<Dim>& settings)
    : scene_(std::move(scene)), settings_(settings), kernel_(settings.smoothing_length),
      time_(settings.start_time) {
  const double support = kernel_.support_radius();
  fluid_grid_ = CellGrid<Dim>(scene_.domain_lower, scene_.domain_upper, support);
  solid_grid_ = CellGrid<Dim>(scene_.domain_lower, scene_.domain_upper, support);
  // one set of cell coordinates serves both grids (compute_fluid_rates)
  if (!fluid_grid_.same_cells_as(solid_grid_))
    throw std::logic_error("fluid and solid cells differ");
  for (std::size_t a = 0; a < scene_.fluid.size(); ++a)
    max_sound_speed_ =
        std::max(max_sound_speed_, scene_.phase_of(scene_.fluid.phase[a]).sound_speed);
  if (max_sound_speed_ == 0.0)
    for (const auto& phase : scene_.phases)
      max_sound_speed_ = std::max(max_sound_speed_, phase.sound_speed);
  // alpha per particle only with the viscosity switch; without it each phase's alpha (alpha_of)
  auto& alpha = scene_.fluid.alpha;
  if (settings_.viscosity_switch) {
    alpha.resize(scene_.fluid.size(), std::numeric_limits<double>::quiet_NaN());
    for (std::size_t a = 0; a < scene_.fluid.size(); ++a)
      if (!std::isfinite(alpha[a])) alpha[a] = scene_.phase_of(scene_.fluid.phase[a]).alpha;
  } else {
    std::vector<double>().swap(alpha); // (`= {}` would keep the capacity)
  }
  for (std::size_t b = 0; b < scene_.bodies.size(); ++b) {
    auto& body = scene_.bodies[b];
    if (time_ < settings_.release_time) body.held = true; // settling: bodies held until release
    place_particles(scene_.solids, static_cast<int>(b), body, body.velocity);
  }
  for (std::size_t k = 0; k < scene_.solids.size(); ++k)
    if (!fluid_grid_.contains(scene_.solids.position[k]))
      throw SimulationError(fmt::format("solid particle {} at ({}) lies outside the domain",
                                        scene_.solids.id[k], scene_.solids.position[k][0]));
  check_state(find_state_faults());
}

template <int Dim>
double Solver<Dim>::next_time_step() const {
  const double h = settings_.smoothing_length;
  double dt = settings_.cfl * h / max_sound_speed_;
  if (settings_.acceleration_factor > 0.0) {
    double max_acceleration = 0.0; // a maximum: the same for any thread count
    const auto& acc = scene_.fluid.acceleration;
#pragma omp parallel for schedule(static) reduction(max : max_acceleration)
    for (std::size_t a = 0; a < acc.size(); ++a)
      max_acceleration = std::max(max_acceleration, dot(acc[a], acc[a]));
    max_acceleration = std::sqrt(max_acceleration);
    if (max_acceleration > 0.0)
      dt = std::min(dt, settings_.acceleration_factor * std::sqrt(h / max_acceleration));
  }
  return dt;
}

template <int Dim>
void Solver<Dim>::step(double dt) {
  for (auto& body : scene_.bodies)
    if (time_ + 0.5 * dt >= settings_.release_time && body.held && body.free_axes != Vec<Dim>{})
      body.held = false; // release at t = 0 (bodies with no free axis stay held)
  if (scene_.tank.gate && time_ + 0.5 * dt >= settings_.release_time) {
    scene_.solids.remove_body(gate_body); // the dam-break gate opens at release
    scene_.tank.gate = false;
    solids_changed_ = true;
  }
  drift_half(dt);
  evaluate_forces(dt);
  const StateFaults faults = kick_and_drift(dt);
  time_ += dt;
  last_time_step_ = dt;
  if (step_count_ == 0) initial_time_step_ = dt;
  ++step_count_;
  check_state(faults);
}

template <int Dim>
void Solver<Dim>::evaluate_rates() {
  auto& f = scene_.fluid;
  for (std::size_t a = 0; a < f.size(); ++a) {
    f.density_mid[a] = f.density[a];
    f.velocity_predicted[a] = f.velocity[a];
  }
  for (std::size_t b = 0; b < scene_.bodies.size(); ++b) {
    auto& body = scene_.bodies[b];
    body.velocity_predicted = body.velocity;
    place_particles(scene_.solids, static_cast<int>(b), body, body.velocity);
  }
  evaluate_forces(0.0);
}

// Step 2: neighbours at the mid-step positions, then P(rho^{n+1/2}), F, D and the reactions.
template <int Dim>
void Solver<Dim>::evaluate_forces(double dt) {
  build_neighbours();
  compute_pressure();
  if (settings_.viscosity_approaching_only) {
    compute_fluid_rates<true>(dt);
    compute_solid_reactions<true>();
  } else {
    compute_fluid_rates<false>(dt);
    compute_solid_reactions<false>();
  }
  compute_body_accelerations();
}

// Step 1: x^{n+1/2} = x^n + dt/2 v^n; rho^{n+1/2} = rho^n + dt/2 D^{n-1/2}; v* = v^n + dt/2
// F^{n-1/2}
template <int Dim>
void Solver<Dim>::drift_half(double dt) {
  auto& f = scene_.fluid;
  const std::size_t n = f.size();
  const double half = 0.5 * dt;
  const auto drift_chunk = [&](std::size_t begin, std::size_t end, std::size_t) {
    for (std::size_t a = begin; a < end; ++a) {
      f.position[a] += half * f.velocity[a];
      f.density_mid[a] = f.density[a] + half * f.density_rate[a];
      f.velocity_predicted[a] = f.velocity[a] + half * f.acceleration[a];
    }
  };
  for_each_chunk_of_particles(n, particle_chunk, drift_chunk);
  for (std::size_t b = 0; b < scene_.bodies.size(); ++b) {
    auto& body = scene_.bodies[b];
    if (body.held) {
      body.velocity = {};
      body.velocity_predicted = {};
    } else {
      body.position += half * body.velocity;
      body.velocity_predicted = body.velocity + half * body.acceleration;
    }
    place_particles(scene_.solids, static_cast<int>(b), body, body.velocity_predicted);
  }
}

template <int Dim>
void Solver<Dim>::build_neighbours() {
  auto& f = scene_.fluid;
  // the particles' cells meanwhile in the pressure, which compute_pressure overwrites
  const std::size_t first_outside = fluid_grid_.sort(f.position, order_, f.pressure, sort_scratch_);
  if (first_outside < f.size()) fail_particle(first_outside, "left the domain");
  f.reorder_for_force_pass(order_);
  if (!scene_.bodies.empty() || step_count_ == 0 || solids_changed_) {
    solids_changed_ = false;
    auto& s = scene_.solids;
    // the solids' cells meanwhile in their scalar scratch, which the reorder then takes
    const std::size_t k =
        solid_grid_.sort(s.position, order_, solid_scalar_scratch_, sort_scratch_);
    if (k < s.size())
      throw SimulationError(fmt::format("t = {:.6g} s, step {}: solid particle {} (body {}) left "
                                        "the domain at ({:.6g}, {:.6g})",
                                        time_, step_count_, s.id[k], s.body[k], s.position[k][0],
                                        s.position[k][1]));
    s.reorder_for_force_pass(order_, solid_scalar_scratch_);
    // with no body the solids are sorted again only when they change: their scratch is not kept
    if (scene_.bodies.empty())
      std::vector<double>().swap(solid_scalar_scratch_); // (`= {}` keeps the capacity)
  }
}

template <int Dim>
void Solver<Dim>::compute_pressure() {
  auto& f = scene_.fluid;
  const std::size_t n = f.size();
  // What the pair sum reads besides the state, in the precision it computes in (only one of
  // the two sets of arrays is kept)
  const bool single_precision = settings_.single_precision_pairs;
  // nu per particle only with the viscosity switch, else the phase's (FluidPairConstants::own_nu)
  const bool nu_per_particle = settings_.viscosity_switch;
  auto& single = single_;
  if (single_precision) {
    single.velocity.resize(n);
    for (auto* field :
         {&single.density, &single.inverse_density, &single.pressure, &single.phase_index})
      field->resize(n);
    if (nu_per_particle) single.nu.resize(n);
  } else {
    inverse_density_.resize(n);
    if (nu_per_particle) nu_.resize(n);
    phase_index_.resize(n);
  }
  // nu_b of every particle once per step, not in each of its pairs; in float as the float pair
  // sum formed it, float(alpha) float(h c / 8) in float (as pair_nu does)
  std::array<double, phase_count> nu_per_alpha_of{};
  for (int p = 0; p < phase_count; ++p)
    nu_per_alpha_of[static_cast<std::size_t>(p)] = phase_nu_per_alpha(p);
  // In shared chunks: an air particle's pressure costs a pow call and a water particle's four
  // multiplications, and the air lies above the water, so in the shares of schedule(static) the
  // thread of the higher indices had most of the work (in the P45 bench, 0.106 s against 0.031 s)
  const auto set_fields_of_chunk = [&](std::size_t begin, std::size_t end, std::size_t) {
    for (std::size_t a = begin; a < end; ++a) {
      f.pressure[a] = tait_pressure(scene_.phase_of(f.phase[a]), f.density_mid[a]);
      const double inverse_density = 1.0 / f.density_mid[a];
      if (!single_precision) {
        inverse_density_[a] = inverse_density;
        if (nu_per_particle)
          nu_[a] = alpha_of(a) * nu_per_alpha_of[static_cast<std::size_t>(f.phase[a])];
        phase_index_[a] = static_cast<double>(f.phase[a]);
        continue;
      }
      for (int d = 0; d < Dim; ++d)
        single.velocity[a][static_cast<std::size_t>(d)] =
            static_cast<float>(f.velocity_predicted[a][d]);
      single.density[a] = static_cast<float>(f.density_mid[a]);
      single.inverse_density[a] = static_cast<float>(inverse_density);
      single.pressure[a] = static_cast<float>(f.pressure[a]);
      if (nu_per_particle)
        single.nu[a] = static_cast<float>(alpha_of(a)) *
                       static_cast<float>(nu_per_alpha_of[static_cast<std::size_t>(f.phase[a])]);
      single.phase_index[a] = static_cast<float>(f.phase[a]);
    }
  };
  for_each_chunk_of_particles(n, particle_chunk, set_fields_of_chunk);
}

// Step 2: F^{n+1/2} and D^{n+1/2} of every fluid particle, gathered over its neighbours
// (paper eqs. 1, 3-9). The sum order per particle is fixed, so results do not depend on threads.
template <int Dim>
template <bool ApproachingOnly>
void Solver<Dim>::compute_fluid_rates(double dt) {
  auto& f = scene_.fluid;
  const auto& s = scene_.solids;
  const std::size_t n = f.size();
  const double h = settings_.smoothing_length;
  const double support_squared = 4.0 * h * h;
  const double r_min = settings_.boundary.r_min;
  const double eight_over_h = 8.0 / h;
  std::array<double, phase_count> sound_speed{}, nu_per_alpha{}, wall_nu_per_alpha{}, mass{};
  for (int p = 0; p < phase_count; ++p) {
    sound_speed[p] = scene_.phases[p].sound_speed;
    nu_per_alpha[p] = phase_nu_per_alpha(p); // nu_i = alpha_i h c_i / 8
    wall_nu_per_alpha[p] = wall_viscosity_factor(p) * nu_per_alpha[p];
    mass[p] = scene_.phases[p].particle_mass;
  }
  static_assert(phase_count == 2, "the pair sum selects between a particle's phase and the other");
  std::array<FluidPairConstants, phase_count> pair_constants{}; // by the phase of particle a
  for (int p = 0; p < phase_count; ++p) {
    FluidPairConstants& k = pair_constants[static_cast<std::size_t>(p)];
    k.own_mass = mass[p];
    k.other_mass = mass[1 - p];
    k.unlike_interface_coefficient = interface_coefficient(
        settings_.epsilon, scene_.phases[p].rest_density, scene_.phases[1 - p].rest_density);
    k.r_min = r_min;
    k.eight_over_smoothing_length = eight_over_h;
    k.approaching_only = ApproachingOnly;
    k.background_pressure = scene_.phases[p].background_pressure;
    // nu_b of either phase without the viscosity switch: what compute_pressure would have put
    // in the per-particle array of the pair sum's type
    const auto pair_nu = [&](int phase) {
      const double alpha = scene_.phases[phase].alpha;
      return settings_.single_precision_pairs
                 ? double(static_cast<float>(alpha) * static_cast<float>(nu_per_alpha[phase]))
                 : alpha * nu_per_alpha[phase];
    };
    k.own_nu = pair_nu(p);
    k.other_nu = pair_nu(1 - p);
  }
  const bool nu_per_particle = settings_.viscosity_switch;
  FluidPairFields<Dim> fields;
  fields.position = f.position.data();
  fields.velocity = f.velocity_predicted.data();
  fields.density = f.density_mid.data();
  fields.inverse_density = inverse_density_.data();
  fields.pressure = f.pressure.data();
  fields.nu = nu_per_particle ? nu_.data() : nullptr;
  fields.phase_index = phase_index_.data();
  fields.count = n;
  FluidPairFields<Dim, float> single_fields;
  const bool single_precision = settings_.single_precision_pairs;
  if (single_precision) {
    single_fields.position = f.position.data();
    single_fields.velocity = single_.velocity.data();
    single_fields.density = single_.density.data();
    single_fields.inverse_density = single_.inverse_density.data();
    single_fields.pressure = single_.pressure.data();
    single_fields.nu = nu_per_particle ? single_.nu.data() : nullptr;
    single_fields.phase_index = single_.phase_index.data();
    single_fields.count = n;
  }
  const auto& kernel = kernel_;
  const auto& boundary = settings_.boundary;
  const bool background = has_background_pressure();
  const Vec<Dim> gravity = settings_.gravity;
  const double closest_squared = settings_.min_solid_distance * settings_.min_solid_distance;
  std::size_t first_too_close = n; // lowest index, so the report does not depend on threads
  double closest_r2 = std::numeric_limits<double>::infinity();
  const auto pair_particle = [&](std::size_t a) {
    const int phase_a = static_cast<int>(f.phase[a]);
    return FluidPairParticle<Dim>{f.position[a],    f.velocity_predicted[a],
                                  f.density_mid[a], 1.0 / f.density_mid[a],
                                  f.pressure[a],    alpha_of(a) * nu_per_alpha[phase_a],
                                  double(phase_a)};
  };

  // The symmetric form (docs/method.md C26): each pair once, from its lower index, with the terms
  // of both particles added to per-particle totals. The cell rows are taken in two passes, even
  // rows then odd: a row writes only to itself and the row above, so the rows of one pass never
  // write to the same particle, and every total is added up in an order fixed by the particle
  // order alone (the row below's pass, its own row's particles in index order), whatever the
  // threads. In each pass a thread first takes the rows that hold its share of the particles (as
  // the gather below takes its chunks), then rows from the back of another's run (ChunkRuns).
  const int team_size = omp_get_max_threads();
  const auto team = static_cast<std::size_t>(team_size);
  const auto add_symmetric_pair_sums = [&](const auto& pair_fields, auto& totals) {
    using Real = std::remove_cv_t<std::remove_reference_t<decltype(*pair_fields.density)>>;
    for (auto& component : totals.acceleration)
      component.resize(n);
    totals.density_rate.resize(n);
    FluidPairAccumulators<Dim, Real> accumulators;
    for (int d = 0; d < Dim; ++d)
      accumulators.acceleration[static_cast<std::size_t>(d)] =
          totals.acceleration[static_cast<std::size_t>(d)].data();
    accumulators.density_rate = totals.density_rate.data();
    const int rows = fluid_grid_.row_count();
    // the rows of one parity, row = parity + 2 j, as chunks j
    const auto runs_of_rows = [&](int parity) {
      const std::size_t count =
          rows > parity ? static_cast<std::size_t>((rows - parity + 1) / 2) : 0;
      return ChunkRuns::by_particle_share(count, n, team, [&](std::size_t j) {
        return std::size_t{fluid_grid_.row_begin(parity + 2 * static_cast<int>(j))};
      });
    };
    std::array<ChunkRuns, 2> row_runs{runs_of_rows(0), runs_of_rows(1)};
#pragma omp parallel num_threads(team_size)
    {
      const auto thread = static_cast<std::size_t>(omp_get_thread_num());
#pragma omp for schedule(static)
      for (std::size_t a = 0; a < n; ++a) {
        for (int d = 0; d < Dim; ++d)
          accumulators.acceleration[static_cast<std::size_t>(d)][a] = Real(0);
        accumulators.density_rate[a] = Real(0);
      } // (the barrier: every total is zero before the first pass)
      for (int parity = 0; parity < 2; ++parity) {
        while (const std::optional<std::size_t> next_row = row_runs[parity].next(thread)) {
          const int row = parity + 2 * static_cast<int>(*next_row);
          FluidPairAccumulators<Dim, Real> row_accumulators = accumulators;
          row_accumulators.write_begin = fluid_grid_.row_begin(row);
          row_accumulators.write_end = fluid_grid_.row_begin(std::min(row + 2, rows));
          const int row_length = fluid_grid_.row_length();
          for (int column = 0; column < row_length; ++column) {
            const std::size_t cell = static_cast<std::size_t>(row) * row_length + column;
            const std::uint32_t cell_end = fluid_grid_.cell_begin(cell + 1);
            const std::array<int, Dim> centre{column, row};
            if (fluid_grid_.cell_begin(cell) == cell_end) continue;
            // one fluid in the cell's whole stencil, which holds every particle's forward ranges
            std::array<CandidateRange, CellGrid<Dim>::stencil_rows> stencil;
            int stencil_count = 0;
            fluid_grid_.for_each_neighbour_range_of_cell(
                centre, [&](std::uint32_t begin, std::uint32_t end) {
                  stencil[static_cast<std::size_t>(stencil_count++)] = {begin, end};
                });
            const CandidatePhases candidate_phases = phases_of_candidates(
                f.phase, f.phase[fluid_grid_.cell_begin(cell)], stencil.data(), stencil_count);
            for (std::uint32_t a = fluid_grid_.cell_begin(cell); a < cell_end; ++a) {
              std::array<CandidateRange, 2> ranges;
              int range_count = 0;
              fluid_grid_.for_each_forward_range_of_cell(
                  centre, a, [&](std::uint32_t begin, std::uint32_t end) {
                    ranges[static_cast<std::size_t>(range_count++)] = {begin, end};
                  });
              add_fluid_pairs_symmetric(pair_fields,
                                        pair_constants[static_cast<std::size_t>(f.phase[a])],
                                        kernel, pair_particle(a), a, ranges.data(), range_count,
                                        row_accumulators, candidate_phases);
            }
          }
        }
#pragma omp barrier // the even rows are done before the odd rows start
      }
    }
  };
  const bool symmetric = settings_.symmetric_pairs;
  if (symmetric) {
    if (single_precision)
      add_symmetric_pair_sums(single_fields, symmetric_float_);
    else
      add_symmetric_pair_sums(fields, symmetric_double_);
  }
  const auto symmetric_sums = [&](const auto& totals, std::size_t a) {
    FluidPairSums<Dim> sums;
    for (int d = 0; d < Dim; ++d)
      sums.acceleration[d] = double(totals.acceleration[static_cast<std::size_t>(d)][a]);
    sums.density_rate = double(totals.density_rate[a]);
    return sums;
  };

  // Cell by cell: the stencil ranges of a cell serve all its particles (the solid grid has the
  // fluid grid's cells), in chunks of 256 cells (16 were slower on 2 threads than the loop over
  // particles: neighbouring particles written by both threads). Each thread first takes the run
  // of chunks that holds its share of the particles, the share that the passes over all particles
  // give it (schedule(static)), so that the rates it writes here are in its own cache when its
  // kick reads them; the particles' work differs (walls, free surface), so a thread done with its
  // run takes chunks from the back of another's (ChunkRuns). Each particle's sums do not depend
  // on the thread that computes them.
  // With the forces, the power of the fluid-solid forces over the step to come (energy budget,
  // method.md §1.10): m_a f^s_a . (v^n + v^{n+1})/2, with v^{n+1} as the kick will compute it,
  // summed per chunk and the chunks in order, so that the total does not depend on the threads.
  const std::size_t cells = fluid_grid_.cell_count();
  constexpr std::size_t chunk = 256;
  const std::size_t chunks = (cells + chunk - 1) / chunk;
  power_per_chunk_.assign(chunks, 0.0);
  const double damping = velocity_damping(dt);
  ChunkRuns runs = ChunkRuns::by_particle_share(chunks, n, team, [&](std::size_t chunk_index) {
    return std::size_t{fluid_grid_.cell_begin(chunk_index * chunk)};
  });
#pragma omp parallel num_threads(team_size) reduction(min : first_too_close, closest_r2)
  {
    const auto thread = static_cast<std::size_t>(omp_get_thread_num());
    while (const std::optional<std::size_t> next_chunk = runs.next(thread)) {
      const std::size_t chunk_index = *next_chunk;
      const std::size_t first_cell = chunk_index * chunk;
      double power = 0.0;
      for (std::size_t cell = first_cell; cell < std::min(first_cell + chunk, cells); ++cell) {
        const std::uint32_t cell_end = fluid_grid_.cell_begin(cell + 1);
        if (fluid_grid_.cell_begin(cell) == cell_end) continue;
        const std::array<int, Dim> centre = fluid_grid_.coordinates_of_cell(cell);
        std::array<CandidateRange, CellGrid<Dim>::stencil_rows> ranges, solid_ranges;
        int range_count = 0, solid_range_count = 0;
        if (!symmetric)
          fluid_grid_.for_each_neighbour_range_of_cell(
              centre, [&](std::uint32_t begin, std::uint32_t end) {
                ranges[static_cast<std::size_t>(range_count++)] = {begin, end};
              });
        solid_grid_.for_each_neighbour_range_of_cell(
            centre, [&](std::uint32_t begin, std::uint32_t end) {
              if (begin < end)
                solid_ranges[static_cast<std::size_t>(solid_range_count++)] = {begin, end};
            });
        // one fluid in the whole stencil (then the cell's own): the pair sum leaves out the
        // unlike-phase terms
        const CandidatePhases candidate_phases =
            symmetric ? CandidatePhases::any
                      : phases_of_candidates(f.phase, f.phase[fluid_grid_.cell_begin(cell)],
                                             ranges.data(), range_count);
        for (std::size_t a = fluid_grid_.cell_begin(cell); a < cell_end; ++a) {
          const int phase_a = static_cast<int>(f.phase[a]);
          FluidPairSums<Dim> pair_sums;
          if (symmetric) {
            pair_sums = single_precision ? symmetric_sums(symmetric_float_, a)
                                         : symmetric_sums(symmetric_double_, a);
          } else {
            const FluidPairConstants& constants = pair_constants[static_cast<std::size_t>(phase_a)];
            const FluidPairParticle<Dim> particle = pair_particle(a);
            pair_sums = single_precision
                            ? sum_fluid_pairs(single_fields, constants, kernel, particle,
                                              ranges.data(), range_count, candidate_phases)
                            : sum_fluid_pairs(fields, constants, kernel, particle, ranges.data(),
                                              range_count, candidate_phases);
          }

          // the fluid-solid terms, where the cell has solid neighbours (what they read of a is
          // loaded only there: most cells have none)
          Vec<Dim> solid_acceleration{};
          if (solid_range_count > 0) {
            const Vec<Dim> x_a = f.position[a];
            const Vec<Dim> v_a = f.velocity_predicted[a];
            const double rho_a = f.density_mid[a];
            const double wall_nu_a = alpha_of(a) * wall_nu_per_alpha[phase_a];
            for (int range = 0; range < solid_range_count; ++range)
              for (std::uint32_t k = solid_ranges[static_cast<std::size_t>(range)].begin;
                   k < solid_ranges[static_cast<std::size_t>(range)].end; ++k) {
                const Vec<Dim> x_ak = x_a - s.position[k];
                const double r2 = dot(x_ak, x_ak);
                if (r2 >= support_squared) continue;
                closest_r2 = std::min(closest_r2, r2);
                if (r2 < closest_squared) first_too_close = std::min(first_too_close, a);
                const double r = std::sqrt(r2);
                const double mass_k = s.mass(k); // (its body's)
                solid_acceleration +=
                    boundary_force(boundary, sound_speed[phase_a], mass[phase_a], mass_k, x_ak, r);
                solid_acceleration += boundary_core_force(boundary, sound_speed[phase_a], x_ak, r);
                if (background)
                  solid_acceleration += boundary_background_force(
                      boundary, kernel, scene_.phases[phase_a].background_pressure, rho_a, x_ak, r);
                const Vec<Dim> v_ak = v_a - s.velocity(k);
                if (!ApproachingOnly || dot(v_ak, x_ak) < 0.0)
                  solid_acceleration += boundary_viscous_force(boundary, kernel, wall_nu_a, rho_a,
                                                               s.density(k), mass_k, x_ak, v_ak, r);
              }
          }

          f.acceleration[a] = pair_sums.acceleration + solid_acceleration + gravity;
          f.density_rate[a] = pair_sums.density_rate;
          if (solid_range_count > 0) {
            const Vec<Dim> end_velocity = kicked_velocity(a, dt, damping);
            power += mass[phase_a] * dot(solid_acceleration, 0.5 * (f.velocity[a] + end_velocity));
          }
        }
      }
      power_per_chunk_[chunk_index] = power;
    }
  }
  closest_solid_distance_ = std::sqrt(closest_r2);
  if (first_too_close < n)
    fail_particle(first_too_close, fmt::format("came closer than {:.3g} m to a solid particle "
                                               "(checks.min_solid_distance)",
                                               settings_.min_solid_distance));
}

// Reaction on every solid particle: F_k = -sum_a m_a (f^BF_ak + f^BV_ak) (method.md §1.6-1.8,
// with the hard core and the background term of docs/method.md C17 and C22 when they are on),
// evaluated with the same functions and arguments as the fluid side, so the pair is exactly
// equal and opposite.
template <int Dim>
template <bool ApproachingOnly>
void Solver<Dim>::compute_solid_reactions() {
  const auto& f = scene_.fluid;
  auto& s = scene_.solids;
  const double h = settings_.smoothing_length;
  const double support_squared = 4.0 * h * h;
  std::array<double, phase_count> sound_speed{}, wall_nu_per_alpha{}, mass{};
  for (int p = 0; p < phase_count; ++p) {
    sound_speed[p] = scene_.phases[p].sound_speed;
    // nu_i = alpha_i h c_i / 8, the same expression as on the fluid side
    wall_nu_per_alpha[p] = wall_viscosity_factor(p) * phase_nu_per_alpha(p);
    mass[p] = scene_.phases[p].particle_mass;
  }
  const auto& kernel = kernel_;
  const auto& boundary = settings_.boundary;
  const bool background = has_background_pressure();

  // Cell by cell, as in compute_fluid_rates: the fluid ranges of a cell serve all its solids.
  // Without the tank's reactions (set_tank_reactions), only the bodies' particles have theirs.
  const std::size_t cells = solid_grid_.cell_count();
  if (solid_grid_.cell_begin(cells) != s.size())
    throw std::logic_error("the solid particles changed since they were last sorted");
  const bool tank_reactions = tank_reactions_;
  const auto reaction_wanted = [&](std::size_t k) { return tank_reactions || s.body[k] >= 0; };
  Vec<Dim> not_computed;
  for (int d = 0; d < Dim; ++d)
    not_computed[d] = std::numeric_limits<double>::quiet_NaN();
#pragma omp parallel for schedule(dynamic, 256)
  for (std::size_t cell = 0; cell < cells; ++cell) {
    const std::uint32_t cell_end = solid_grid_.cell_begin(cell + 1);
    if (solid_grid_.cell_begin(cell) == cell_end) continue;
    bool any_wanted = false;
    for (std::size_t k = solid_grid_.cell_begin(cell); k < cell_end; ++k) {
      if (reaction_wanted(k)) {
        any_wanted = true;
      } else {
        s.force[k] = not_computed;
      }
    }
    if (!any_wanted) continue;
    std::array<CandidateRange, CellGrid<Dim>::stencil_rows> ranges;
    int range_count = 0;
    fluid_grid_.for_each_neighbour_range_of_cell(
        solid_grid_.coordinates_of_cell(cell), [&](std::uint32_t begin, std::uint32_t end) {
          if (begin < end) ranges[static_cast<std::size_t>(range_count++)] = {begin, end};
        });
    for (std::size_t k = solid_grid_.cell_begin(cell); k < cell_end; ++k) {
      if (!reaction_wanted(k)) continue;
      const Vec<Dim> x_k = s.position[k];
      const Vec<Dim> v_k = s.velocity(k); // its body's, as are its mass and density
      const double mass_k = s.mass(k);
      const double density_k = s.density(k);
      Vec<Dim> force{};
      for (int range = 0; range < range_count; ++range)
        for (std::uint32_t a = ranges[static_cast<std::size_t>(range)].begin;
             a < ranges[static_cast<std::size_t>(range)].end; ++a) {
          const Vec<Dim> x_ak = f.position[a] - x_k;
          const double r2 = dot(x_ak, x_ak);
          if (r2 >= support_squared) continue;
          const double r = std::sqrt(r2);
          const int phase_a = static_cast<int>(f.phase[a]);
          Vec<Dim> acceleration_a =
              boundary_force(boundary, sound_speed[phase_a], mass[phase_a], mass_k, x_ak, r);
          acceleration_a += boundary_core_force(boundary, sound_speed[phase_a], x_ak, r);
          if (background)
            acceleration_a += boundary_background_force(boundary, kernel,
                                                        scene_.phases[phase_a].background_pressure,
                                                        f.density_mid[a], x_ak, r);
          const Vec<Dim> v_ak = f.velocity_predicted[a] - v_k;
          if (!ApproachingOnly || dot(v_ak, x_ak) < 0.0)
            acceleration_a +=
                boundary_viscous_force(boundary, kernel, alpha_of(a) * wall_nu_per_alpha[phase_a],
                                       f.density_mid[a], density_k, mass_k, x_ak, v_ak, r);
          force -= mass[phase_a] * acceleration_a;
        }
      s.force[k] = force;
    }
  }
}

template <int Dim>
void Solver<Dim>::compute_body_accelerations() {
  const auto& s = scene_.solids;
  for (auto& body : scene_.bodies)
    body.fluid_force = {};
  for (std::size_t k = 0; k < s.size(); ++k) // fixed order: the reduction is thread-independent
    if (s.body[k] >= 0)
      scene_.bodies[static_cast<std::size_t>(s.body[k])].fluid_force += s.force[k];
  for (auto& body : scene_.bodies)
    body.acceleration =
        body.held ? Vec<Dim>{} : body.acceleration_from(body.fluid_force, settings_.gravity);
}

// What check_state finds wrong with fluid particle a, the first of: a non-finite state, a
// position outside the domain, a density outside [0.5, 2] rho_0 (any_state_fault makes the same
// tests without the early returns: a test changed or added here belongs there too, or the kick
// would not look for it)
template <int Dim>
[[gnu::always_inline]] inline StateFault Solver<Dim>::state_fault(std::size_t a) const {
  const auto& f = scene_.fluid;
  bool finite = std::isfinite(f.density[a]);
  for (int d = 0; d < Dim; ++d)
    finite = finite && std::isfinite(f.velocity[a][d]) && std::isfinite(f.position[a][d]);
  if (!finite) return StateFault::non_finite;
  // comparisons only (the kick does this for every particle, and 3 divisions here were more than
  // its own 2): the sort's own check catches a particle on the rounding of the upper edge
  if (!fluid_grid_.within_bounds(f.position[a])) return StateFault::outside;
  const double rest_density = scene_.phase_of(f.phase[a]).rest_density;
  if (f.density[a] < 0.5 * rest_density || f.density[a] > 2.0 * rest_density)
    return StateFault::density;
  return StateFault::none;
}

template <int Dim>
bool Solver<Dim>::any_state_fault(std::size_t begin, std::size_t end) const {
  const auto& f = scene_.fluid;
  static_assert(phase_count == 2, "the rest density selected between two phases");
  const double water_rest_density = scene_.phase_of(Phase::water).rest_density;
  const double air_rest_density = scene_.phase_of(Phase::air).rest_density;
  const Vec<Dim> lower = fluid_grid_.lower(), upper = fluid_grid_.upper();
  constexpr double largest = std::numeric_limits<double>::max();
  const double* density = f.density.data();
  const double* velocity = f.velocity.data()->c.data();
  const double* position = f.position.data()->c.data();
  unsigned faulty = 0;
  for (std::size_t a = begin; a < end; ++a) {
    // state_fault's tests, each 1 where it fails: !(|x| <= largest) is 1 for a NaN and an
    // infinity (not finite), as !(x >= lower) is for a NaN
    unsigned fails = !(std::abs(density[a]) <= largest);
    for (std::size_t d = 0; d < Dim; ++d) {
      const double x = position[Dim * a + d];
      fails |= !(std::abs(velocity[Dim * a + d]) <= largest);
      fails |= !(x >= lower[static_cast<int>(d)]);
      fails |= !(x < upper[static_cast<int>(d)]);
    }
    const double rest_density = f.phase[a] == Phase::water ? water_rest_density : air_rest_density;
    fails |= !(density[a] >= 0.5 * rest_density);
    fails |= !(density[a] <= 2.0 * rest_density);
    faulty |= fails;
  }
  return faulty != 0;
}

// Step 3: v^{n+1} = v^n + dt F; x^{n+1} = x^{n+1/2} + dt/2 v^{n+1};
// rho^{n+1} = rho^n (2 + eps)/(2 - eps), eps = dt D / rho^{n+1/2}
template <int Dim>
StateFaults Solver<Dim>::kick_and_drift(double dt) {
  auto& f = scene_.fluid;
  const std::size_t n = f.size();
  const double half = 0.5 * dt;
  const double damping = velocity_damping(dt);
  const bool switched = settings_.viscosity_switch;
  // With the kick, the checks of check_state on the new state, in the same pass
  // (each thread's lowest offenders, then the lowest of all: the same for any threads)
  std::vector<StateFaults> faults_of_thread(static_cast<std::size_t>(omp_get_max_threads()),
                                            StateFaults::none(n));
  const auto kick_and_drift_chunk = [&](std::size_t begin, std::size_t end, std::size_t thread) {
    for (std::size_t a = begin; a < end; ++a) {
      f.velocity[a] = kicked_velocity(a, dt, damping);
      f.position[a] += half * f.velocity[a];
      const double eps = dt * f.density_rate[a] / f.density_mid[a];
      f.density[a] *= (2.0 + eps) / (2.0 - eps);
    }
    if (switched) // (alpha's update reads nothing that the kick writes)
      for (std::size_t a = begin; a < end; ++a)
        f.alpha[a] = switched_alpha(a, dt);
    if (any_state_fault(begin, end)) // then which, and the lowest of each kind
      for (std::size_t a = begin; a < end; ++a)
        faults_of_thread[thread].offer(state_fault(a), a);
  };
  for_each_chunk_of_particles(n, particle_chunk, kick_and_drift_chunk);
  StateFaults faults = StateFaults::none(n);
  for (const StateFaults& thread_faults : faults_of_thread)
    faults.merge(thread_faults);
  // the work of every fluid-solid force over the step, times dt below: the fluid side's power,
  // summed with the forces (compute_fluid_rates), and the bodies' power
  double work = 0.0;
  for (const double power : power_per_chunk_)
    work += power;
  for (std::size_t b = 0; b < scene_.bodies.size(); ++b) {
    auto& body = scene_.bodies[b];
    if (!body.held) {
      const Vec<Dim> start_velocity = body.velocity;
      body.velocity += dt * body.acceleration;
      body.position += half * body.velocity;
      work += dot(body.fluid_force, 0.5 * (start_velocity + body.velocity));
    }
    place_particles(scene_.solids, static_cast<int>(b), body, body.velocity);
  }
  boundary_work_ += dt * work;
  return faults;
}

// The factor on v^{n+1} of a step of dt: exp(-rate dt) while the settling damps
template <int Dim>
double Solver<Dim>::velocity_damping(double dt) const {
  return time_ + 0.5 * dt < settings_.damping_end_time ? std::exp(-settings_.damping_rate * dt)
                                                       : 1.0;
}

// Viscosity switch (Morris & Monaghan 1997): d alpha/dt = -(alpha - alpha_min)/tau + S,
// tau = h/(decay c), S = max(-div v, 0)(alpha_max - alpha) with -div v = D/rho (continuity)
template <int Dim>
double Solver<Dim>::switched_alpha(std::size_t a, double dt) const {
  const auto& f = scene_.fluid;
  const PhaseConstants& phase = scene_.phase_of(f.phase[a]);
  const double alpha = f.alpha[a];
  const double tau = settings_.smoothing_length / (settings_.switch_decay * phase.sound_speed);
  const double compression = std::max(f.density_rate[a] / f.density_mid[a], 0.0);
  const double rate = -(alpha - settings_.alpha_min) / tau + compression * (phase.alpha - alpha);
  return std::clamp(alpha + dt * rate, std::min(settings_.alpha_min, phase.alpha), phase.alpha);
}

template <int Dim>
StateFaults Solver<Dim>::find_state_faults() const {
  const std::size_t n = scene_.fluid.size();
  StateFaults faults = StateFaults::none(n);
#pragma omp parallel for schedule(static) reduction(lowest : faults)
  for (std::size_t a = 0; a < n; ++a)
    faults.offer(state_fault(a), a);
  return faults;
}

// Stops the run at the first (lowest-index) offending particle of each check, so that the report
// does not depend on the threads, and when the time step has collapsed.
template <int Dim>
void Solver<Dim>::check_state(const StateFaults& faults) const {
  const std::size_t n = scene_.fluid.size();
  if (faults.non_finite < n)
    fail_particle(faults.non_finite, "has a non-finite position, velocity or density");
  if (faults.outside < n) fail_particle(faults.outside, "left the domain");
  if (faults.density < n) fail_particle(faults.density, "has a density outside [0.5, 2] rho_0");
  if (step_count_ > 0 && initial_time_step_ > 0.0 && last_time_step_ < 1e-4 * initial_time_step_)
    throw SimulationError(fmt::format("t = {:.6g} s, step {}: the time step collapsed to {:.3g} s "
                                      "(initial {:.3g} s): accelerations are diverging",
                                      time_, step_count_, last_time_step_, initial_time_step_));
}

template <int Dim>
void Solver<Dim>::fail_particle(std::size_t a, const std::string& what) const {
  const auto& f = scene_.fluid;
  std::string position, velocity;
  for (int d = 0; d < Dim; ++d) {
    position += fmt::format("{}{:.6g}", d ? ", " : "", f.position[a][d]);
    velocity += fmt::format("{}{:.6g}", d ? ", " : "", f.velocity[a][d]);
  }
  throw SimulationError(fmt::format(
      "t = {:.6g} s, step {}: fluid particle {} ({}) {}: position ({}) m, velocity ({}) m/s, "
      "density {:.6g} kg/m^3",
      time_, step_count_, f.id[a], f.phase[a] == Phase::water ? "water" : "air", what, position,
      velocity, f.density[a]));
}

template class Solver<2>;

} // namespace slamsph
