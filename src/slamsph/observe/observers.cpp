#include "slamsph/observe/observers.hpp"

#include "slamsph/physics/kernel.hpp"

#include <cmath>
#include <set>

namespace slamsph {

PlateProbes make_plate_probes(const Case& c, const Scene<2>& scene, int body) {
  PlateProbes probes;
  probes.body = body;
  probes.positions = c.probe_positions;
  probes.half_width = c.probe_half_width;
  probes.bottom_band = 2.0 * c.smoothing_length();
  const auto& plate = scene.bodies.at(static_cast<std::size_t>(body));
  for (double x_probe : probes.positions) {
    std::set<long> columns;
    for (std::size_t k = 0; k < scene.solids.size(); ++k) {
      if (scene.solids.body[k] != body) continue;
      const double x = scene.solids.body_offset[k][0];
      if (std::abs(x - x_probe) <= probes.half_width + 1e-9)
        columns.insert(std::lround(x / plate.column_spacing));
    }
    probes.window_columns.push_back(static_cast<int>(columns.size()));
    probes.window_widths.push_back(static_cast<double>(columns.size()) * plate.column_spacing);
  }
  return probes;
}

ProbeReading read_plate_probes(const PlateProbes& probes, const Scene<2>& scene) {
  const auto& s = scene.solids;
  const auto& plate = scene.bodies.at(static_cast<std::size_t>(probes.body));
  const std::size_t count = probes.positions.size();
  ProbeReading reading{std::vector<double>(count, 0.0), std::vector<double>(count, 0.0)};
  for (std::size_t k = 0; k < s.size(); ++k) {
    if (s.body[k] != probes.body) continue;
    const Vec2& offset = s.body_offset[k];
    const bool bottom = offset[1] - plate.local_lower[1] <= probes.bottom_band + 1e-9;
    for (std::size_t p = 0; p < count; ++p) {
      if (std::abs(offset[0] - probes.positions[p]) > probes.half_width + 1e-9) continue;
      reading.pressure[p] += s.force[k][1];
      if (bottom) reading.pressure_bottom[p] += s.force[k][1];
    }
  }
  for (std::size_t p = 0; p < count; ++p) {
    const double width = probes.window_widths[p];
    reading.pressure[p] = width > 0.0 ? reading.pressure[p] / width : 0.0;
    reading.pressure_bottom[p] = width > 0.0 ? reading.pressure_bottom[p] / width : 0.0;
  }
  return reading;
}

FluidReading read_fluid(const Scene<2>& scene) {
  FluidReading r;
  const auto& f = scene.fluid;
  std::size_t air_count = 0;
  for (std::size_t a = 0; a < f.size(); ++a) {
    const PhaseConstants& phase = scene.phase_of(f.phase[a]);
    const double speed2 = dot(f.velocity[a], f.velocity[a]);
    const double kinetic = 0.5 * phase.particle_mass * speed2;
    if (f.phase[a] == Phase::water) {
      r.kinetic_water += kinetic;
      r.max_water_speed = std::max(r.max_water_speed, std::sqrt(speed2));
    } else {
      r.kinetic_air += kinetic;
      if (std::sqrt(speed2) > r.max_air_speed) {
        r.max_air_speed = std::sqrt(speed2);
        r.max_air_speed_location = f.position[a];
      }
      r.mean_air_gauge_pressure += tait_pressure(phase, f.density[a]);
      ++air_count;
    }
    const Vec2& x = f.position[a];
    bool through = false;
    if (scene.tank.present) {
      const auto& lo = scene.tank.inner_layer_lower;
      const auto& hi = scene.tank.inner_layer_upper;
      through = x[0] < lo[0] || x[0] > hi[0] || x[1] < lo[1] || (scene.tank.lid && x[1] > hi[1]);
    }
    for (const auto& body : scene.bodies) {
      const Vec2 lo = body.lower();
      const Vec2 hi = body.upper();
      through = through || (x[0] > lo[0] && x[0] < hi[0] && x[1] > lo[1] && x[1] < hi[1]);
    }
    if (through) ++r.penetrations;
  }
  if (air_count > 0) r.mean_air_gauge_pressure /= static_cast<double>(air_count);
  for (const auto& body : scene.bodies)
    r.kinetic_bodies += 0.5 * body.mass * dot(body.velocity, body.velocity);
  return r;
}

double interpolate_pressure(const Scene<2>& scene, double smoothing_length, const Vec2& point) {
  const WendlandC2<2> kernel(smoothing_length);
  const auto& f = scene.fluid;
  double weighted = 0.0, weights = 0.0;
  for (std::size_t b = 0; b < f.size(); ++b) {
    const double w = kernel.value(norm(point - f.position[b]));
    if (w == 0.0) continue;
    const PhaseConstants& phase = scene.phase_of(f.phase[b]);
    const double volume = phase.particle_mass / f.density[b];
    weighted += tait_pressure(phase, f.density[b]) * w * volume;
    weights += w * volume;
  }
  return weights > 0.0 ? weighted / weights : std::nan("");
}

void EventTracker::observe_body(double time, double midpoint_time, double gap, double velocity,
                                double acceleration) {
  const bool faster = !touchdown_speed.seen || -velocity > touchdown_speed.value;
  touchdown_speed.offer(-velocity, time);
  if (faster) touchdown_gap = gap;
  peak_acceleration.offer(acceleration, midpoint_time);
}

void EventTracker::observe_probes(double time, const ProbeReading& reading) {
  peak_pressure.resize(reading.pressure.size());
  peak_pressure_bottom.resize(reading.pressure.size());
  for (std::size_t p = 0; p < reading.pressure.size(); ++p) {
    peak_pressure[p].offer(reading.pressure[p], time);
    peak_pressure_bottom[p].offer(reading.pressure_bottom[p], time);
  }
}

void EventTracker::observe_fluid(double time, const FluidReading& reading) {
  max_air_speed.offer(reading.max_air_speed, time);
  max_penetrations = std::max(max_penetrations, reading.penetrations);
}

} // namespace slamsph
