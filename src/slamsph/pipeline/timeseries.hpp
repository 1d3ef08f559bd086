// The columns of timeseries.csv as one table of {name, unit, value}: the header ("name [unit]")
// and every row are formed from the same entries, so that a column's label and its value cannot
// drift apart. Units are SI, per unit span in 2D (J/m, N/m).
#pragma once

#include "slamsph/case/case.hpp"
#include "slamsph/observe/observers.hpp"
#include "slamsph/solver/solver.hpp"

#include <functional>
#include <string>
#include <vector>

namespace slamsph {

/// What one row is read from: the state at the row's time, and the readings that several columns
/// share, formed once per row.
struct TimeseriesSample {
  const Solver<2>& solver;
  const Scene<2>& scene;
  const FluidReading& fluid;
  ProbeReading probes;        // the plate's probes; empty without a plate
  PhaseMixing mixing;         // zero without air
  WaterFront front;           // zero without output.water_front_columns
  double closest_solid = 0.0; // smallest fluid-solid distance since the last row [m]
};

struct TimeseriesColumn {
  std::string name;
  std::string unit;
  std::function<double(const TimeseriesSample&)> value;
};

class TimeseriesTable {
public:
  /// The columns of case `c`; `probes` are the plate's (the scene's body 0), null without a plate.
  TimeseriesTable(const Case& c, const PlateProbes* probes);

  const std::vector<TimeseriesColumn>& columns() const { return columns_; }
  /// "name [unit]" of every column, in order.
  std::vector<std::string> header() const;
  /// Every column's value for the current state of `solver`.
  std::vector<double> row(const Solver<2>& solver, const FluidReading& fluid,
                          double closest_solid) const;

private:
  std::vector<TimeseriesColumn> columns_;
  const PlateProbes* probes_ = nullptr;
  bool phase_mixing_ = false;
  bool water_front_ = false;
  double mixing_radius_ = 0.0;
  double front_distance_ = 0.0;
};

} // namespace slamsph
