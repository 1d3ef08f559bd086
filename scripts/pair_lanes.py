#!/usr/bin/python3
"""How many SIMD groups the gather pair sum evaluates per particle, by a model of its loop
(issue: performance; docs/performance.md).

  /usr/bin/python3 scripts/pair_lanes.py [--side 120] [--every 3]

The particles are a square lattice of spacing dp, jittered by 0.05 dp, with h = 1.5 dp (the
bench's). They are sorted by cell as the solver sorts them (row-major cells, the particles of a
cell in lattice order). For each particle away from the edges, the candidates are those of the
cell rows of its stencil, each row one contiguous range, taken in groups of `lanes` as
solver/fluid_pairs.cpp takes them: full groups from the range's start, then the range's last
partial group as the `lanes` particles that end where the range ends. A group is evaluated unless
all its own candidates lie beyond 2h (1 + 1e-4), the gather's skip (before b430fd9 the test took
every particle of the group's window, the partial group's padding lanes included). Printed per particle: candidates,
neighbours within 2h, groups evaluated and the lanes they hold, for the cell shapes given; and the
groups a loop would evaluate if it merged consecutive groups whose near lanes do not collide (each
lane keeps its terms in order, so such a merge would not change the sums' bits; not built); and
the groups per particle that a loop taking two particles of a cell together would evaluate, a
group for both where it is near either (tried, not kept).
"""
import argparse

import numpy as np


def lattice(side, seed=1):
    random = np.random.default_rng(seed)
    xs, ys = np.meshgrid(np.arange(side), np.arange(side), indexing="xy")
    return np.stack([xs.ravel(), ys.ravel()], 1) + random.normal(0.0, 0.05, (side * side, 2))


def sorted_by_cell(positions, width, height):
    cx = np.floor(positions[:, 0] / width).astype(int)
    cy = np.floor(positions[:, 1] / height).astype(int)
    columns = cx.max() + 1
    cell = cy * columns + cx
    order = np.lexsort((np.arange(len(positions)), cell))  # stable: lattice order in a cell
    cells = cell[order]
    begins = np.searchsorted(cells, np.arange(cells.max() + 2))
    return positions[order], begins, columns, cells.max() // columns + 1


def groups_per_particle(positions, support, width, height, lanes, every):
    sorted_positions, begins, columns, rows = sorted_by_cell(positions, width, height)
    reach_x = int(np.ceil(support / width))
    reach_y = int(np.ceil(support / height))
    skip_squared = (support * 1.0001) ** 2
    cell_of = np.searchsorted(begins, np.arange(len(sorted_positions)), side="right") - 1
    totals = dict(candidates=0, neighbours=0, all_groups=0, groups_by_window=0, groups=0, merged=0,
                  particles=0, paired=0, paired_particles=0)

    def walk(a, counted):
        """The masks of near lanes of a's groups, in the loop's order (and its counts)."""
        x_a = sorted_positions[a]
        ix, iy = int(x_a[0] // width), int(x_a[1] // height)
        masks = []
        for row in range(iy - reach_y, iy + reach_y + 1):
            begin = begins[row * columns + ix - reach_x]
            end = begins[row * columns + ix + reach_x + 1]
            r_squared = ((sorted_positions[begin:end] - x_a) ** 2).sum(1)
            if counted:
                totals["candidates"] += end - begin
                totals["neighbours"] += int((r_squared < support * support).sum())
            first = begin
            while first < end:
                # the partial group's window may reach back into other cells' particles
                group = first if first + lanes <= end else max(0, end - lanes)
                window = ((sorted_positions[group:group + lanes] - x_a) ** 2).sum(1)
                near = window < skip_squared
                mask = 0  # the lanes of this range that hold a candidate within reach
                for lane in range(lanes):
                    if first <= group + lane < end and near[lane]:
                        mask |= 1 << lane
                if counted:
                    if near.any():  # the skip before b430fd9: every lane, padding included
                        totals["groups_by_window"] += 1
                    if mask:  # the skip now: the group's own lanes only
                        totals["groups"] += 1
                    totals["all_groups"] += 1
                masks.append(mask)
                first = group + lanes
        return masks

    for a in range(0, len(sorted_positions), every):
        x_a = sorted_positions[a]
        ix, iy = int(x_a[0] // width), int(x_a[1] // height)
        if not (reach_x < ix < columns - reach_x - 1 and reach_y < iy < rows - reach_y - 1):
            continue
        totals["particles"] += 1
        masks = walk(a, True)
        # a and the next particle of its cell in one pass, a group evaluated for both where it
        # is near either (tried, not kept: docs/performance.md)
        if a + 1 < len(sorted_positions) and cell_of[a + 1] == cell_of[a]:
            totals["paired_particles"] += 1
            totals["paired"] += sum(1 for own, next_mask in zip(masks, walk(a + 1, False))
                                    if own or next_mask)
        pending = 0
        for mask in masks:
            if mask == 0:
                continue
            if mask & pending:
                totals["merged"] += 1
                pending = 0
            pending |= mask
        totals["merged"] += 1 if pending else 0
    count = totals.pop("particles")
    paired = totals.pop("paired") / max(1, totals.pop("paired_particles"))
    figures = {key: value / count for key, value in totals.items()}
    figures["paired"] = paired
    return figures


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--side", type=int, default=120, help="lattice side, particles")
    parser.add_argument("--every", type=int, default=3, help="model every n-th particle")
    args = parser.parse_args()
    h = 1.5
    support = 2.0 * h
    positions = lattice(args.side)
    print("cells (width x height), lanes: candidates, neighbours; groups: all, evaluated with the "
          "padding lanes tested (before b430fd9), evaluated now (their lanes), merged; evaluated per "
          "particle if two particles of a cell took their groups together")
    for width, height, lanes in [(2 * h, 2 * h, 8), (2 * h, 2 * h, 16), (2 * h, 2 * h, 4),
                                 (h, 2 * h, 8), (h / 2, 2 * h, 8), (2 * h / 3, 2 * h / 3, 8)]:
        figures = groups_per_particle(positions, support, width, height, lanes, args.every)
        print(f"{width / h:.2f}h x {height / h:.2f}h, {lanes:2d}: {figures['candidates']:5.1f}, "
              f"{figures['neighbours']:4.1f}; {figures['all_groups']:5.2f}, "
              f"{figures['groups_by_window']:5.2f}, {figures['groups']:5.2f} "
              f"({figures['groups'] * lanes:5.1f}), {figures['merged']:5.2f}; "
              f"{figures['paired']:5.2f}")


if __name__ == "__main__":
    main()
