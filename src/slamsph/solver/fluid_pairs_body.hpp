// The pair sum's body (included by fluid_pairs.cpp once per instruction-set build, inside a
// namespace of its own; no include guard on purpose): the templates of the sum, and the four
// entry points gather() and symmetric() in double and float. The includer defines
// SLAMSPH_PAIR_AVX512 for the AVX-512 build, whose gather form is written out in AVX-512 vectors
// (gather_avx512).

// Where a group's terms of the other particle b go (the symmetric form only).
enum class Reactions { none, to_accumulators, to_lanes };
template <Reactions where>
using ReactionsTo = std::integral_constant<Reactions, where>;

// Tables of lane weights for a range's last, partial group: `from` is 0 in its first `lanes`
// entries and 1 after, `to` 1 and then 0. The `lanes` entries from (lanes - k) are then the
// weights of lane >= k and of lane < k.
template <typename Real>
struct LaneWeightTables {
  static constexpr int lanes = pair_lanes_of<Real>;
  static constexpr std::array<Real, 2 * lanes> make(Real before, Real after) {
    std::array<Real, 2 * lanes> table{};
    for (int i = 0; i < 2 * lanes; ++i)
      table[static_cast<std::size_t>(i)] = i < lanes ? before : after;
    return table;
  }
  alignas(64) static constexpr std::array<Real, 2 * lanes> from = make(Real(0), Real(1));
  alignas(64) static constexpr std::array<Real, 2 * lanes> to = make(Real(1), Real(0));
};

// The radius of the skip test, squared: 2h (1 + 1e-4), the margin that fluid_pair_sum_of's
// any_near explains. Every build's test must use this one value, or their bits would differ.
template <int Dim>
inline double skip_radius_squared_of(const WendlandC2<Dim>& kernel) {
  const double skip_radius = 1.0001 * kernel.support_radius();
  return skip_radius * skip_radius;
}

#if defined(SLAMSPH_PAIR_AVX512)
// AVX-512 vectors of the pair arithmetic's type: 8 lanes of double, 16 of float, with the few
// operations the gather below uses, each one IEEE operation as in the compiled lane loop.
template <typename Real>
struct Avx512Lanes;

template <>
struct Avx512Lanes<double> {
  using V = __m512d;
  static constexpr int lanes = 8;
  static V set(double value) { return _mm512_set1_pd(value); }
  static V load(const double* values) { return _mm512_loadu_pd(values); }
  static V add(V a, V b) { return _mm512_add_pd(a, b); }
  static V subtract(V a, V b) { return _mm512_sub_pd(a, b); }
  static V multiply(V a, V b) { return _mm512_mul_pd(a, b); }
  static V divide(V a, V b) { return _mm512_div_pd(a, b); }
  // (the zero-masked form, all lanes: GCC 12 warns of _mm512_sqrt_pd's undefined source)
  static V square_root(V a) { return _mm512_maskz_sqrt_pd(0xff, a); }
  // std::max(a, b) lane by lane: a < b ? b : a
  static V max(V a, V b) {
    return _mm512_mask_blend_pd(_mm512_cmp_pd_mask(a, b, _CMP_LT_OQ), a, b);
  }
  // value where v < 0, else +0
  static V where_negative(V v, V value) {
    return _mm512_maskz_mov_pd(_mm512_cmp_pd_mask(v, _mm512_setzero_pd(), _CMP_LT_OQ), value);
  }
  static unsigned equal(V a, V b) { return _mm512_cmp_pd_mask(a, b, _CMP_EQ_OQ); }
  // where (lanes in `mask`) ? if_set : if_clear
  static V select(unsigned mask, V if_set, V if_clear) {
    return _mm512_mask_blend_pd(static_cast<__mmask8>(mask), if_clear, if_set);
  }
  static V absolute(V a) { return _mm512_abs_pd(a); }
  // the x and the y of `lanes` (x, y) pairs
  static void split_pairs(const double* xy, V& x, V& y) {
    const __m512i x_of_pairs = _mm512_setr_epi64(0, 2, 4, 6, 8, 10, 12, 14);
    const __m512i y_of_pairs = _mm512_setr_epi64(1, 3, 5, 7, 9, 11, 13, 15);
    const V low = _mm512_loadu_pd(xy), high = _mm512_loadu_pd(xy + 8);
    x = _mm512_permutex2var_pd(low, x_of_pairs, high);
    y = _mm512_permutex2var_pd(low, y_of_pairs, high);
  }
  // the lanes' partial sums in lane order, from +0
  static double sum_of_lanes(V v) {
    alignas(64) std::array<double, lanes> values;
    _mm512_store_pd(values.data(), v);
    double sum = 0.0;
    for (const double value : values)
      sum += value;
    return sum;
  }
};

template <>
struct Avx512Lanes<float> {
  using V = __m512;
  static constexpr int lanes = 16;
  static V set(double value) { return _mm512_set1_ps(float(value)); }
  static V load(const float* values) { return _mm512_loadu_ps(values); }
  static V add(V a, V b) { return _mm512_add_ps(a, b); }
  static V subtract(V a, V b) { return _mm512_sub_ps(a, b); }
  static V multiply(V a, V b) { return _mm512_mul_ps(a, b); }
  static V divide(V a, V b) { return _mm512_div_ps(a, b); }
  static V square_root(V a) { return _mm512_maskz_sqrt_ps(0xffff, a); }
  static V max(V a, V b) {
    return _mm512_mask_blend_ps(_mm512_cmp_ps_mask(a, b, _CMP_LT_OQ), a, b);
  }
  static V where_negative(V v, V value) {
    return _mm512_maskz_mov_ps(_mm512_cmp_ps_mask(v, _mm512_setzero_ps(), _CMP_LT_OQ), value);
  }
  static unsigned equal(V a, V b) { return _mm512_cmp_ps_mask(a, b, _CMP_EQ_OQ); }
  static V select(unsigned mask, V if_set, V if_clear) {
    return _mm512_mask_blend_ps(static_cast<__mmask16>(mask), if_clear, if_set);
  }
  static V absolute(V a) { return _mm512_abs_ps(a); }
  static void split_pairs(const float* xy, V& x, V& y) {
    const __m512i x_of_pairs =
        _mm512_setr_epi32(0, 2, 4, 6, 8, 10, 12, 14, 16, 18, 20, 22, 24, 26, 28, 30);
    const __m512i y_of_pairs =
        _mm512_setr_epi32(1, 3, 5, 7, 9, 11, 13, 15, 17, 19, 21, 23, 25, 27, 29, 31);
    const V low = _mm512_loadu_ps(xy), high = _mm512_loadu_ps(xy + 16);
    x = _mm512_permutex2var_ps(low, x_of_pairs, high);
    y = _mm512_permutex2var_ps(low, y_of_pairs, high);
  }
  // the lanes' partial sums pairwise in the general sum's tree (lane i + lane i + width), then
  // in double
  static double sum_of_lanes(V v) {
    const __m256 eight = _mm256_add_ps(_mm512_maskz_extractf32x8_ps(0xff, v, 0),
                                       _mm512_maskz_extractf32x8_ps(0xff, v, 1));
    const __m128 four = _mm_add_ps(_mm256_castps256_ps128(eight), _mm256_extractf128_ps(eight, 1));
    const __m128 two = _mm_add_ps(four, _mm_movehl_ps(four, four));
    return double(_mm_cvtss_f32(_mm_add_ss(two, _mm_shuffle_ps(two, two, 1))));
  }
};

// x_ab (in double, where it is a small difference of two large numbers) of the candidates from
// `group` on, 8 at a time, rounded to Real, |x_ab|^2 in Real, and which lanes lie within `radius
// squared` by |x_ab|^2 in double (any_near below: the same test).
template <typename Real>
struct GroupOffsets {
  typename Avx512Lanes<Real>::V x, y, r_squared;
  unsigned near = 0;
};
template <typename Real>
[[gnu::always_inline]] inline GroupOffsets<Real>
offsets_of_group(const double* position, std::size_t group, __m512d x_a, __m512d y_a,
                 __m512d radius_squared) {
  using L = Avx512Lanes<Real>;
  __m512d x[L::lanes / 8], y[L::lanes / 8];
  GroupOffsets<Real> o;
  for (int eight = 0; eight < L::lanes / 8; ++eight) {
    __m512d x_b, y_b;
    Avx512Lanes<double>::split_pairs(position + 2 * (group + static_cast<std::size_t>(8 * eight)),
                                     x_b, y_b);
    x[eight] = _mm512_sub_pd(x_a, x_b);
    y[eight] = _mm512_sub_pd(y_a, y_b);
    const __m512d r_squared =
        _mm512_add_pd(_mm512_mul_pd(x[eight], x[eight]), _mm512_mul_pd(y[eight], y[eight]));
    o.near |= static_cast<unsigned>(_mm512_cmp_pd_mask(r_squared, radius_squared, _CMP_LT_OQ))
              << (8 * eight);
    if constexpr (std::is_same_v<Real, double>) {
      // r^2 as the general sum forms it, (+0 + x^2) + y^2: the same bits, since x^2 >= +0
      o.x = x[eight], o.y = y[eight], o.r_squared = r_squared;
    }
  }
  if constexpr (std::is_same_v<Real, float>) {
    o.x = _mm512_insertf32x8(_mm512_castps256_ps512(_mm512_maskz_cvtpd_ps(0xff, x[0])),
                             _mm512_maskz_cvtpd_ps(0xff, x[1]), 1);
    o.y = _mm512_insertf32x8(_mm512_castps256_ps512(_mm512_maskz_cvtpd_ps(0xff, y[0])),
                             _mm512_maskz_cvtpd_ps(0xff, y[1]), 1);
    o.r_squared = _mm512_add_ps(_mm512_mul_ps(o.x, o.x), _mm512_mul_ps(o.y, o.y));
  }
  return o;
}

// The gather form (fluid_pair_sum_of below, which the other builds run) written out in AVX-512
// vectors: the same operations in the same order, so every build gives the same bits
// (tests/cli/determinism.sh compares the AVX2 and baseline builds with it; the unit tests compare
// its one-fluid form with its general one). What it does that the compiled lane loop does not: a
// group's x_ab, formed for its skip test, serves its terms too, and the lanes' sums stay in
// registers from one range to the next (docs/performance.md). OwnPhaseOnly as below.
template <typename Real, bool ApproachingOnly, bool NuPerParticle, bool OwnPhaseOnly>
FluidPairSums<2> gather_avx512(const FluidPairFields<2, Real>& fields,
                               const FluidPairConstants& constants, const WendlandC2<2>& kernel,
                               const FluidPairParticle<2>& particle, const CandidateRange* ranges,
                               int range_count) {
  using L = Avx512Lanes<Real>;
  using V = typename L::V;
  constexpr int lanes = L::lanes;
  const double* position = fields.position[0].c.data(); // x, y of each particle in turn
  const Real* velocity;                                 // vx, vy of each particle in turn
  if constexpr (std::is_same_v<Real, double>)
    velocity = fields.velocity[0].c.data();
  else
    velocity = fields.velocity[0].data();
  const Real* density = fields.density;
  const Real* inverse_density = fields.inverse_density;
  const Real* pressure = fields.pressure;
  const Real* nu = fields.nu;
  const V zero = L::set(0.0), one = L::set(1.0);
  const __m512d x_a = _mm512_set1_pd(particle.position[0]);
  const __m512d y_a = _mm512_set1_pd(particle.position[1]);
  const V vx_a = L::set(Real(particle.velocity[0])), vy_a = L::set(Real(particle.velocity[1]));
  const V rho_a = L::set(Real(particle.density));
  const V inverse_rho_a = L::set(Real(particle.inverse_density));
  // P_a + 2 P_bg (docs/method.md C22), as in the general sum
  const V p_a = L::set(Real(particle.pressure + 2.0 * constants.background_pressure));
  const V nu_a = L::set(Real(particle.nu)), own_nu = L::set(Real(constants.own_nu));
  const V own_mass = L::set(Real(constants.own_mass));
  // (the general form's b of the other phase)
  const V other_mass = L::set(Real(constants.other_mass)),
          other_nu = L::set(Real(constants.other_nu));
  const V unlike_interface_coefficient = L::set(Real(constants.unlike_interface_coefficient));
  const V phase_a = L::set(Real(particle.phase_index)), two = L::set(2.0);
  const Real* phase_index = fields.phase_index;
  const V r_min = L::set(Real(constants.r_min));
  const V minus_eight_over_h = L::set(-Real(constants.eight_over_smoothing_length));
  const V half_inverse_h = L::set(Real(kernel.half_inverse_smoothing_length));
  const V gradient_normalisation = L::set(Real(kernel.gradient_normalisation));
  const __m512d skip_radius_squared = _mm512_set1_pd(skip_radius_squared_of(kernel));
  V acceleration_x = zero, acceleration_y = zero, density_rate = zero;

  // `weight` is the lanes' 1 or 0 (a range's last group), or null for a full group
  const auto add_group = [&](std::size_t group, const GroupOffsets<Real>& o, const V* weight)
      __attribute__((always_inline)) {
    const V r = L::square_root(o.r_squared);
    // grad_a W_ab = grad_factor x_ab (Wendland C2, kernel.hpp): s = max(1 - r/(2h), 0)
    const V s = L::max(L::subtract(one, L::multiply(r, half_inverse_h)), zero);
    V grad_factor = L::multiply(L::multiply(L::multiply(gradient_normalisation, s), s), s);
    if (weight != nullptr) grad_factor = L::multiply(*weight, grad_factor);
    V vx_b, vy_b;
    L::split_pairs(velocity + 2 * group, vx_b, vy_b);
    // v_ab . x_ab, summed from +0 as the general sum does
    const V v_dot_x = L::add(L::add(zero, L::multiply(L::subtract(vx_a, vx_b), o.x)),
                             L::multiply(L::subtract(vy_a, vy_b), o.y));
    const V rho_b = L::load(density + group);
    const V inverse_rho_b = L::load(inverse_density + group);
    // the lanes whose b is of a's phase: all of them in the one-fluid form
    const unsigned like_phase =
        OwnPhaseOnly ? (1u << lanes) - 1u : L::equal(L::load(phase_index + group), phase_a);
    const V mass_b = OwnPhaseOnly ? own_mass : L::select(like_phase, own_mass, other_mass);
    // Continuity (paper eq. 1): rho_a (m_b/rho_b) v_ab . grad_a W_ab
    density_rate =
        L::add(density_rate, L::multiply(L::multiply(rho_a, L::multiply(mass_b, inverse_rho_b)),
                                         L::multiply(grad_factor, v_dot_x)));
    // Pressure term (paper eq. 3): (P_a + P_b) / (rho_a rho_b)
    const V pressure_ab = L::multiply(L::add(p_a, L::load(pressure + group)),
                                      L::multiply(inverse_rho_a, inverse_rho_b));
    V bracket = pressure_ab;
    // Interface term (paper eq. 4): eps |(rho0_a - rho0_b)/(rho0_a + rho0_b)| |pressure term|, +0
    // for like phases
    if constexpr (!OwnPhaseOnly)
      bracket =
          L::add(bracket, L::multiply(L::select(like_phase, zero, unlike_interface_coefficient),
                                      L::absolute(pressure_ab)));
    // Viscosity (paper eqs. 6-8): -8 [nu/rho]_ab v_ab . x_ab / (max(r, r_min) h), [nu/rho]_ab as
    // (nu_a + nu_b) / (rho_a + rho_b) for like phases, 2 nu_a nu_b / (nu_a rho_a + nu_b rho_b)
    // for unlike ones
    V nu_b = own_nu;
    if constexpr (NuPerParticle)
      nu_b = L::load(nu + group);
    else if constexpr (!OwnPhaseOnly)
      nu_b = L::select(like_phase, own_nu, other_nu);
    V numerator = L::add(nu_a, nu_b), denominator = L::add(rho_a, rho_b);
    if constexpr (!OwnPhaseOnly) {
      numerator = L::select(like_phase, numerator, L::multiply(L::multiply(two, nu_a), nu_b));
      denominator = L::select(like_phase, denominator,
                              L::add(L::multiply(nu_a, rho_a), L::multiply(nu_b, rho_b)));
    }
    const V viscous = L::divide(L::multiply(L::multiply(minus_eight_over_h, numerator), v_dot_x),
                                L::multiply(denominator, L::max(r, r_min)));
    bracket = L::add(bracket, ApproachingOnly ? L::where_negative(v_dot_x, viscous) : viscous);
    // Momentum (paper eq. 3): dv_a/dt = -sum_b m_b [ ... ] grad_a W_ab
    const V force_factor = L::multiply(L::multiply(mass_b, bracket), grad_factor);
    acceleration_x = L::subtract(acceleration_x, L::multiply(force_factor, o.x));
    acceleration_y = L::subtract(acceleration_y, L::multiply(force_factor, o.y));
  };

  const std::size_t n = fields.count; // at least `lanes` (the caller's test)
  for (int range = 0; range < range_count; ++range) {
    const std::size_t end = ranges[range].end;
    std::size_t first = ranges[range].begin;
    for (; first + lanes <= end; first += lanes) {
      const GroupOffsets<Real> o =
          offsets_of_group<Real>(position, first, x_a, y_a, skip_radius_squared);
      if (o.near == 0) continue; // a group with no candidate within reach adds nothing
      add_group(first, o, nullptr);
    }
    if (first == end) continue;
    // the range's last, partial group, as in the general sum
    const std::size_t group = std::min<std::size_t>(end >= lanes ? end - lanes : 0, n - lanes);
    const int lane_first = static_cast<int>(first - group);
    const int lane_end = static_cast<int>(end - group);
    const GroupOffsets<Real> o =
        offsets_of_group<Real>(position, group, x_a, y_a, skip_radius_squared);
    constexpr unsigned all_lanes = (1u << lanes) - 1u;
    const unsigned own_lanes = (all_lanes << lane_first) & (all_lanes >> (lanes - lane_end));
    if ((o.near & own_lanes) == 0) continue;
    const V weight =
        L::multiply(L::load(LaneWeightTables<Real>::from.data() + (lanes - lane_first)),
                    L::load(LaneWeightTables<Real>::to.data() + (lanes - lane_end)));
    add_group(group, o, &weight);
  }

  FluidPairSums<2> sums;
  sums.acceleration[0] = L::sum_of_lanes(acceleration_x);
  sums.acceleration[1] = L::sum_of_lanes(acceleration_y);
  sums.density_rate = L::sum_of_lanes(density_rate);
  return sums;
}
#endif

// The pair sum of particle a. Gather form (Symmetric false): a's terms (paper eqs. 1, 3-8) over
// every candidate, returned. Symmetric form (docs/method.md C26): every candidate has an index
// above a, and b's terms, equal and opposite, are added to `accumulators` with a's. OwnPhaseOnly:
// every candidate is of a's phase (CandidatePhases::own_only), so the unlike-phase terms, which
// would be selected in no lane, are not formed.
template <int Dim, typename Real, bool ApproachingOnly, bool Symmetric, bool NuPerParticle,
          bool OwnPhaseOnly>
[[gnu::always_inline]] inline FluidPairSums<Dim>
fluid_pair_sum_of(const FluidPairFields<Dim, Real>& fields, const FluidPairConstants& constants,
                  const WendlandC2<Dim>& kernel, const FluidPairParticle<Dim>& particle,
                  const CandidateRange* ranges, int range_count, std::size_t a = 0,
                  const FluidPairAccumulators<Dim, Real>* accumulators = nullptr) {
  constexpr int lanes = pair_lanes_of<Real>;
#if defined(SLAMSPH_PAIR_AVX512)
  if constexpr (Dim == 2 && !Symmetric) {
    if (fields.count >= static_cast<std::size_t>(lanes))
      return gather_avx512<Real, ApproachingOnly, NuPerParticle, OwnPhaseOnly>(
          fields, constants, kernel, particle, ranges, range_count);
  }
#endif
  const Vec<Dim>* position = fields.position;
  const PairVelocity<Dim, Real>* velocity = fields.velocity;
  const Real* density = fields.density;
  const Real* inverse_density = fields.inverse_density;
  const Real* pressure = fields.pressure;
  const Real* nu = fields.nu;
  const Real* phase_index = fields.phase_index;
  const Vec<Dim> x_a = particle.position;
  std::array<Real, Dim> v_a;
  for (int d = 0; d < Dim; ++d)
    v_a[d] = Real(particle.velocity[d]);
  const Real rho_a = Real(particle.density);
  const Real inverse_rho_a = Real(particle.inverse_density);
  // The background pressure P_bg of a and of every b, added here once (docs/method.md C22; 0 in
  // the paper): the pressure and interface terms see (P_a + P_bg) + (P_b + P_bg)
  const Real p_a = Real(particle.pressure + 2.0 * constants.background_pressure);
  const Real nu_a = Real(particle.nu);
  const Real phase_a = Real(particle.phase_index);
  // local copies: a select between two loads from memory would keep a branch in the loop
  const Real own_mass = Real(constants.own_mass), other_mass = Real(constants.other_mass);
  const Real unlike_interface_coefficient = Real(constants.unlike_interface_coefficient);
  const Real r_min = Real(constants.r_min);
  const Real eight_over_h = Real(constants.eight_over_smoothing_length);
  const Real own_nu = Real(constants.own_nu), other_nu = Real(constants.other_nu);
  // the symmetric form: m_a, m_a / rho_a, and where b's terms go
  const Real mass_a = own_mass;
  const Real volume_a = own_mass * inverse_rho_a;
  std::array<Real*, Dim> reaction_acceleration{};
  Real* reaction_density_rate = nullptr;
  if constexpr (Symmetric) {
    for (int d = 0; d < Dim; ++d)
      reaction_acceleration[d] = accumulators->acceleration[d];
    reaction_density_rate = accumulators->density_rate;
  }

  std::array<std::array<Real, lanes>, Dim> acceleration_lanes{};
  std::array<Real, lanes> density_rate_lanes{};
  // b's terms of a group, when they cannot be added in place (Reactions::to_lanes)
  std::array<std::array<Real, lanes>, Dim> reaction_acceleration_lanes;
  std::array<Real, lanes> reaction_density_rate_lanes;
  // One candidate b in one lane; in_range is 1, or 0 for a lane that only pads a group.
  const auto add_pair = [&](int lane, std::size_t b, Real in_range, auto reactions)
      __attribute__((always_inline)) {
    // x_ab in double, where it is a small difference of two large numbers, then in Real
    std::array<Real, Dim> x_ab;
    for (int d = 0; d < Dim; ++d)
      x_ab[d] = Real(x_a[d] - position[b][d]);
    Real r_squared = Real(0);
    for (int d = 0; d < Dim; ++d)
      r_squared += x_ab[d] * x_ab[d];
    const Real r = std::sqrt(r_squared);
    // grad_a W_ab = grad_factor x_ab: zero outside the support, and x_ab = 0 for b = a
    const Real grad_factor = in_range * kernel.gradient_factor_unchecked(r);
    Real v_dot_x = Real(0);
    for (int d = 0; d < Dim; ++d)
      v_dot_x += (v_a[d] - velocity[b][d]) * x_ab[d];
    const Real rho_b = density[b];
    const Real inverse_rho_b = inverse_density[b];
    const bool like_phase = OwnPhaseOnly || phase_index[b] == phase_a;
    const Real mass_b = like_phase ? own_mass : other_mass;
    // (without the viscosity switch nu is the phase's: a select, as for the mass)
    Real nu_b;
    if constexpr (NuPerParticle)
      nu_b = nu[b];
    else
      nu_b = like_phase ? own_nu : other_nu;

    density_rate_lanes[lane] +=
        continuity_term(rho_a, mass_b * inverse_rho_b, grad_factor * v_dot_x);

    const Real pressure_ab = pressure_term(p_a, pressure[b], inverse_rho_a, inverse_rho_b);
    Real bracket = pressure_ab;
    // (for like phases the interface term is +0, which leaves every term's bits as they are)
    if constexpr (!OwnPhaseOnly)
      bracket += interface_term(like_phase ? Real(0) : unlike_interface_coefficient, pressure_ab);
    // both forms are evaluated and one is selected, so that the loop has no branch
    const ViscosityRatio<Real> like_ratio = like_phase_viscosity_fraction(nu_a, nu_b, rho_a, rho_b);
    const ViscosityRatio<Real> unlike_ratio =
        OwnPhaseOnly ? like_ratio : unlike_phase_viscosity_fraction(nu_a, nu_b, rho_a, rho_b);
    const Real viscous = viscosity_term(like_phase ? like_ratio : unlike_ratio, v_dot_x,
                                        std::max(r, r_min), eight_over_h);
    bracket += (!ApproachingOnly || v_dot_x < Real(0)) ? viscous : Real(0);
    // Momentum (paper eq. 3): dv_a/dt = -sum_b m_b [ ... ] grad_a W_ab
    for (int d = 0; d < Dim; ++d)
      acceleration_lanes[d][lane] -= mass_b * bracket * grad_factor * x_ab[d];

    // b's terms, the same equations seen from b: x_ba = -x_ab, v_ba = -v_ab and grad_b W_ba =
    // -grad_a W_ab, with the bracket symmetric in a and b
    if constexpr (decltype(reactions)::value != Reactions::none) {
      // Continuity (paper eq. 1) of b: rho_b (m_a/rho_a) v_ba . grad_b W_ba
      const Real density_rate_b = continuity_term(rho_b, volume_a, grad_factor * v_dot_x);
      // Momentum (paper eq. 3) of b: -m_a [ ... ] grad_b W_ba
      std::array<Real, Dim> acceleration_b;
      for (int d = 0; d < Dim; ++d)
        acceleration_b[d] = mass_a * bracket * grad_factor * x_ab[d];
      if constexpr (decltype(reactions)::value == Reactions::to_accumulators) {
        reaction_density_rate[b] += density_rate_b;
        for (int d = 0; d < Dim; ++d)
          reaction_acceleration[d][b] += acceleration_b[d];
      } else {
        reaction_density_rate_lanes[lane] = density_rate_b;
        for (int d = 0; d < Dim; ++d)
          reaction_acceleration_lanes[d][lane] = acceleration_b[d];
      }
    }
  };
  // where b's terms of a group go: nowhere in the gather form; in place in the symmetric one
  using InPlace = std::conditional_t<Symmetric, ReactionsTo<Reactions::to_accumulators>,
                                     ReactionsTo<Reactions::none>>;

  // Whether any of the candidates in lanes [lane_first, lane_end) of the group that starts at
  // `group` lies within 2h (1 + 1e-4) of a, by x_ab in double as the pair terms form it (the
  // minimum over the lanes; the AVX-512 build's gather_avx512 compares them as one mask). In the
  // gather form a group with none is skipped: it adds exactly nothing (its other lanes, the
  // padding of a range's last group, are weighted 0). Beyond that radius the kernel's s = 1 -
  // r/(2h) is negative in every lane, in double and in float (r, rounded to Real, and r/(2h) are
  // within 1e-6 of exact), so grad_a W_ab = 0 and every term is +0 or -0; a running sum starts at
  // +0 and so is never -0, and adding a zero leaves it unchanged to the bit. About a third of the
  // gather's groups of 8 hold no candidate within the support (scripts/pair_lanes.py; testing the
  // padding lanes of a range's last group too evaluated 8 % more groups); of the symmetric form's
  // groups of 16, whose ranges start after a, 4 %: too few to pay for the test
  // (docs/performance.md).
  constexpr bool skip_far_groups = !Symmetric;
  const double skip_radius_squared = skip_radius_squared_of(kernel);
  const auto any_near = [&](std::size_t group, int lane_first, int lane_end)
      __attribute__((always_inline)) {
    if constexpr (!skip_far_groups) {
      return true;
    } else {
      double closest_squared = std::numeric_limits<double>::infinity();
      // (clang, which builds only the fuzz target, does not vectorise this minimum and says so;
      // GCC does, and the measured gain is GCC's)
#if defined(__clang__)
#pragma clang diagnostic push
#pragma clang diagnostic ignored "-Wpass-failed"
#endif
#pragma omp simd reduction(min : closest_squared)
      for (int lane = 0; lane < lanes; ++lane) {
        const std::size_t b = group + static_cast<std::size_t>(lane);
        double r_squared = 0.0;
        for (int d = 0; d < Dim; ++d) {
          const double x_ab = x_a[d] - position[b][d];
          r_squared += x_ab * x_ab;
        }
        const bool in_range = (lane >= lane_first) & (lane < lane_end);
        closest_squared = std::min(closest_squared,
                                   in_range ? r_squared : std::numeric_limits<double>::infinity());
      }
#if defined(__clang__)
#pragma clang diagnostic pop
#endif
      return closest_squared < skip_radius_squared;
    }
  };

  const std::size_t n = fields.count;
  for (int range = 0; range < range_count; ++range) {
    const std::size_t end = ranges[range].end;
    std::size_t first = ranges[range].begin; // 64-bit indices: the loads are seen as contiguous
    for (; first + lanes <= end; first += lanes) {
      if (!any_near(first, 0, lanes)) continue;
#pragma omp simd
      for (int lane = 0; lane < lanes; ++lane)
        add_pair(lane, first + static_cast<std::size_t>(lane), Real(1), InPlace{});
    }
    if (first == end) continue;
    if (n >= lanes) {
      // The range's last, partial group, as the `lanes` particles that end where the range
      // ends (or start at 0): contiguous loads, and the lanes outside [first, end) count zero.
      const std::size_t group = std::min<std::size_t>(end >= lanes ? end - lanes : 0, n - lanes);
      const int lane_first = static_cast<int>(first - group);
      const int lane_end = static_cast<int>(end - group);
      if (!any_near(group, lane_first, lane_end)) continue;
      // the lanes' weights, 1 in [lane_first, lane_end) and 0 outside, as two windows of
      // constant tables (computed in the loop from the lane index, GCC built the loop with
      // half-width vectors: docs/performance.md)
      const Real* from_weight = LaneWeightTables<Real>::from.data() + (lanes - lane_first);
      const Real* to_weight = LaneWeightTables<Real>::to.data() + (lanes - lane_end);
      // In the symmetric form b's terms are added in place where no other thread may be
      // writing to the group (the padding lanes add exactly zero), else lane by lane.
      if (!Symmetric ||
          (group >= accumulators->write_begin && group + lanes <= accumulators->write_end)) {
#pragma omp simd
        for (int lane = 0; lane < lanes; ++lane)
          add_pair(lane, group + static_cast<std::size_t>(lane),
                   from_weight[lane] * to_weight[lane], InPlace{});
      } else if constexpr (Symmetric) {
#pragma omp simd
        for (int lane = 0; lane < lanes; ++lane)
          add_pair(lane, group + static_cast<std::size_t>(lane),
                   from_weight[lane] * to_weight[lane], ReactionsTo<Reactions::to_lanes>{});
        for (int lane = lane_first; lane < lane_end; ++lane) {
          const std::size_t b = group + static_cast<std::size_t>(lane);
          reaction_density_rate[b] += reaction_density_rate_lanes[lane];
          for (int d = 0; d < Dim; ++d)
            reaction_acceleration[d][b] += reaction_acceleration_lanes[d][lane];
        }
      }
    } else { // fewer fluid particles than lanes: one lane per remaining candidate
      const int remaining = static_cast<int>(end - first);
      for (int lane = 0; lane < remaining; ++lane)
        add_pair(lane, first + static_cast<std::size_t>(lane), Real(1), InPlace{});
    }
  }

  FluidPairSums<Dim> sums;
  if constexpr (std::is_same_v<Real, float>) {
    // the lanes' partial sums pairwise, in a fixed tree (lane i + lane i + width), then in double
#pragma GCC unroll 8
    for (int width = lanes / 2; width >= 1; width /= 2)
#pragma GCC unroll 16
      for (int lane = 0; lane < width; ++lane) {
        for (int d = 0; d < Dim; ++d)
          acceleration_lanes[d][lane] += acceleration_lanes[d][lane + width];
        density_rate_lanes[lane] += density_rate_lanes[lane + width];
      }
    for (int d = 0; d < Dim; ++d)
      sums.acceleration[d] = double(acceleration_lanes[d][0]);
    sums.density_rate = double(density_rate_lanes[0]);
  } else {
    // the lanes' partial sums in lane order
    for (int lane = 0; lane < lanes; ++lane) {
      for (int d = 0; d < Dim; ++d)
        sums.acceleration[d] += acceleration_lanes[d][lane];
      sums.density_rate += density_rate_lanes[lane];
    }
  }
  if constexpr (Symmetric) { // a's own terms, once all its pairs are done
    for (int d = 0; d < Dim; ++d)
      reaction_acceleration[d][a] += Real(sums.acceleration[d]);
    reaction_density_rate[a] += Real(sums.density_rate);
  }
  return sums;
}

// The sum for one arithmetic type and form, with the case's switches (viscosity on approaching
// pairs only; nu per particle or per phase) and the candidates' phases taken out of the loop.
template <typename Real, bool Symmetric, bool OwnPhaseOnly>
[[gnu::always_inline]] inline FluidPairSums<2> fluid_pair_sum_of_phases(
    const FluidPairFields<2, Real>& fields, const FluidPairConstants& constants,
    const WendlandC2<2>& kernel, const FluidPairParticle<2>& particle, const CandidateRange* ranges,
    int range_count, std::size_t a, const FluidPairAccumulators<2, Real>* accumulators) {
  // (direct calls, no lambda: with the target clones this code once had, a lambda was a function
  // of its own, compiled for the baseline instruction set rather than for each clone: 2.7x slower)
  if (fields.nu != nullptr) {
    if (constants.approaching_only)
      return fluid_pair_sum_of<2, Real, true, Symmetric, true, OwnPhaseOnly>(
          fields, constants, kernel, particle, ranges, range_count, a, accumulators);
    return fluid_pair_sum_of<2, Real, false, Symmetric, true, OwnPhaseOnly>(
        fields, constants, kernel, particle, ranges, range_count, a, accumulators);
  }
  if (constants.approaching_only)
    return fluid_pair_sum_of<2, Real, true, Symmetric, false, OwnPhaseOnly>(
        fields, constants, kernel, particle, ranges, range_count, a, accumulators);
  return fluid_pair_sum_of<2, Real, false, Symmetric, false, OwnPhaseOnly>(
      fields, constants, kernel, particle, ranges, range_count, a, accumulators);
}

template <typename Real, bool Symmetric>
[[gnu::always_inline]] inline FluidPairSums<2>
fluid_pair_sum_switched(const FluidPairFields<2, Real>& fields, const FluidPairConstants& constants,
                        const WendlandC2<2>& kernel, const FluidPairParticle<2>& particle,
                        const CandidateRange* ranges, int range_count,
                        CandidatePhases candidate_phases, std::size_t a = 0,
                        const FluidPairAccumulators<2, Real>* accumulators = nullptr) {
  if (candidate_phases == CandidatePhases::own_only)
    return fluid_pair_sum_of_phases<Real, Symmetric, true>(fields, constants, kernel, particle,
                                                           ranges, range_count, a, accumulators);
  return fluid_pair_sum_of_phases<Real, Symmetric, false>(fields, constants, kernel, particle,
                                                          ranges, range_count, a, accumulators);
}

// The entry points of this build, one per arithmetic type and form (out of line, so that each is
// compiled for the build's instruction set).
FluidPairSums<2> gather(const FluidPairFields<2>& fields, const FluidPairConstants& constants,
                        const WendlandC2<2>& kernel, const FluidPairParticle<2>& particle,
                        const CandidateRange* ranges, int range_count,
                        CandidatePhases candidate_phases) {
  return fluid_pair_sum_switched<double, false>(fields, constants, kernel, particle, ranges,
                                                range_count, candidate_phases);
}

FluidPairSums<2> gather(const FluidPairFields<2, float>& fields,
                        const FluidPairConstants& constants, const WendlandC2<2>& kernel,
                        const FluidPairParticle<2>& particle, const CandidateRange* ranges,
                        int range_count, CandidatePhases candidate_phases) {
  return fluid_pair_sum_switched<float, false>(fields, constants, kernel, particle, ranges,
                                               range_count, candidate_phases);
}

void symmetric(const FluidPairFields<2>& fields, const FluidPairConstants& constants,
               const WendlandC2<2>& kernel, const FluidPairParticle<2>& particle, std::size_t a,
               const CandidateRange* ranges, int range_count,
               const FluidPairAccumulators<2, double>& accumulators,
               CandidatePhases candidate_phases) {
  fluid_pair_sum_switched<double, true>(fields, constants, kernel, particle, ranges, range_count,
                                        candidate_phases, a, &accumulators);
}

void symmetric(const FluidPairFields<2, float>& fields, const FluidPairConstants& constants,
               const WendlandC2<2>& kernel, const FluidPairParticle<2>& particle, std::size_t a,
               const CandidateRange* ranges, int range_count,
               const FluidPairAccumulators<2, float>& accumulators,
               CandidatePhases candidate_phases) {
  fluid_pair_sum_switched<float, true>(fields, constants, kernel, particle, ranges, range_count,
                                       candidate_phases, a, &accumulators);
}
