// Observers: read-only measurements of the solver state (method.md §1.10). They never change it.
#pragma once

#include "slamsph/case/case.hpp"
#include "slamsph/scene/scene.hpp"

#include <optional>
#include <vector>

namespace slamsph {

/// Strip-force pressure probes on a body (method.md §1.10, A13): p = sum F_k,y / (n_col dx_col)
/// over the body particles whose column lies within +-half_width of the probe.
struct PlateProbes {
  int body = 0;
  std::vector<double> positions; // distance from body centre [m]
  double half_width = 0.0;
  double bottom_band = 0.0;          // "bottom only": particles within this height of the bottom
  std::vector<double> window_widths; // n_columns x column spacing, per probe [m]
  std::vector<int> window_columns;
};

PlateProbes make_plate_probes(const Case& c, const Scene<2>& scene, int body);

struct ProbeReading {
  std::vector<double> pressure;        // all particles of the window's columns [Pa]
  std::vector<double> pressure_bottom; // only particles within the bottom band [Pa]
};
ProbeReading read_plate_probes(const PlateProbes& probes, const Scene<2>& scene);

struct FluidReading {
  double kinetic_water = 0.0; // [J/m]
  double kinetic_air = 0.0;   // [J/m]
  double kinetic_bodies = 0.0;
  // Energy budget (method.md §1.10): sum m (-g . x) of fluids and bodies, measured from y = 0,
  // and sum m u(rho) of the fluids with the Tait internal energy u (zero at rho_0).
  double potential_fluid = 0.0;  // [J/m]
  double internal_fluid = 0.0;   // [J/m]
  double potential_bodies = 0.0; // [J/m]
  double max_water_speed = 0.0;
  double max_air_speed = 0.0;
  Vec2 max_air_speed_location{};
  double mean_air_gauge_pressure = 0.0; // [Pa], of P(rho) at the current density
  std::size_t penetrations = 0; // fluid particles past the tank's inner layer or inside a body
  // Water surface (or air-water interface) from the highest water particle of each dp-wide
  // column, away from the side walls and the plate: mean (+ dp/2) and max - min of the column tops.
  double water_level = 0.0;
  double water_level_spread = 0.0;
  Vec2 tank_force{};        // total force of the fluid on the tank [N/m]
  Vec2 tank_bottom_force{}; // on the tank particles below the inner bottom face y = 0
};
FluidReading read_fluid(const Scene<2>& scene, double dp, const Vec2& gravity);

/// The largest air-particle speed and where it is (zero speed when there is no air).
struct AirSpeedReading {
  double speed = 0.0;
  Vec2 location{};
};
AirSpeedReading read_max_air_speed(const Scene<2>& scene);

/// Kernel-interpolated (Shepard-normalised) pressure at a point, over fluid particles only:
/// p(x) = sum_b P_b W(x - x_b) V_b / sum_b W(x - x_b) V_b, V_b = m_b / rho_b. NaN if no neighbour.
double interpolate_pressure(const Scene<2>& scene, double smoothing_length, const Vec2& point);

/// Water front and column height (dam break, method.md §3 case 3): the largest x of a water
/// particle that has a water neighbour within `bulk_distance` (isolated droplets ignored), and the
/// largest y of such a particle within `wall_band` of the leftmost water particle (the boundary
/// force holds a column 1-2 dp off the wall, so the column is read at the water's own left edge).
struct WaterFront {
  double front_x = 0.0;
  double column_height = 0.0;
};
WaterFront read_water_front(const Scene<2>& scene, double bulk_distance, double wall_band);

/// Interpenetration of the phases (two-phase dam break, method.md §3 case 4): the fluid particles
/// with no particle of their own phase within `radius` and at least 3 of the other, i.e. single
/// air particles inside the water and single water particles inside the air.
struct PhaseMixing {
  std::size_t air_in_water = 0;
  std::size_t water_in_air = 0;
};
PhaseMixing read_phase_mixing(const Scene<2>& scene, double radius);

/// Peak and event tracking over the run, fed once per step after release.
class EventTracker {
public:
  struct Peak {
    double value = 0.0;
    double time = 0.0;
    bool seen = false;
    void offer(double v, double t) {
      if (!seen || v > value) value = v, time = t, seen = true;
    }
  };

  /// Returns true when this step set a new touch-down speed (the caller then records the air
  /// flow at that instant with observe_touchdown_air).
  bool observe_body(double time, double midpoint_time, double gap, double velocity,
                    double acceleration, double gravity);
  void observe_touchdown_air(double speed, const Vec2& location);
  void observe_probes(double time, const ProbeReading& reading);
  void observe_fluid(double time, const FluidReading& reading);

  Peak touchdown_speed; // max downward plate speed (-V_y); also where the plate's KE starts to fall
  double touchdown_gap = 0.0;
  double touchdown_max_air_speed = 0.0; // largest air speed at the touch-down step, and where
  Vec2 touchdown_max_air_location{};
  // Deceleration onset: the first mid-step at which the plate acceleration exceeds -g by more
  // than onset_fraction g (upward), with the gap and speed there.
  static constexpr double onset_fraction = 0.05;
  bool onset_seen = false;
  double onset_time = 0.0, onset_gap = 0.0, onset_speed = 0.0;
  Peak peak_acceleration; // max dV_y/dt (+ up)
  std::vector<Peak> peak_pressure;
  std::vector<Peak> peak_pressure_bottom;
  Peak max_air_speed;
  std::size_t max_penetrations = 0;
};

} // namespace slamsph
