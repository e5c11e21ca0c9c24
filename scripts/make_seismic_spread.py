#!/usr/bin/python3
"""Writes a marine seismic spread topology (topologies/seismic_spread.json is its default output;
docs/seismic-spread.md describes the layout and the choices behind each number).

    scripts/make_seismic_spread.py [--streamers N] [--current VC] [--no-turn] [--duration S]
                                   [--heave A,T] [--waves A,T[,DIR]] [--sea HS,TP[,DIR]] OUT.json

A vessel heading +x tows N streamers (6 km, 25 m segments, neutrally buoyant, 50 mm), each on its
own lead-in from the stern, their heads tied by 100 m separation ropes, the outer heads pulled
out by two paravanes (foils with a vertical span) on spread ropes, each paravane on its own wide
tow from the vessel; birds (in-line foils with a PD depth law) every 300 m hold 8 m; a tail buoy
(a drogue) ends every streamer. The vessel runs straight for an hour, turns 180 deg to starboard
on a 3 km radius and runs straight again; the current is across the tow, towards +y. With
--heave A,T the vessel's stern heaves by A m at the encounter period T s (ramped in over 60 s;
calm water by default); with --waves A,T[,DIR] the water itself moves in a regular deep-water swell
of amplitude A m and period T s travelling towards DIR deg (default 180: against the tow's first
heading, a head sea), ramped in over 60 s; --sea HS,TP[,DIR] makes it an irregular JONSWAP sea of
significant height HS m and peak period TP s instead.
"""
import argparse
import json
import math

SPEED = 2.5  # [m/s]
STREAMER_LENGTH = 6000.0  # [m]
SEGMENT = 25.0  # [m] streamer segment
BIRD_SPACING = 300.0  # [m]
SEPARATION = 100.0  # [m] between streamer heads
STRETCH = 25.0  # [m] head junction to the first bird
SPREAD_ROPE = 150.0  # [m] paravane to outer head
HEAD_SETBACK = 800.0  # [m] heads behind the stern, nominal (sets the lead-ins' lengths)
DEPTH = 8.0  # [m] the birds' commanded depth
STRAIGHT = 3600.0  # [s] before the line change
TURN_RADIUS = 3000.0  # [m]
# The off-centring weight: 0.51 (the other shipped tows) damps the Nyquist mode too little for
# the growing mode the inner heads show in the turn at dt = 0.25 s (docs/model.md section 8).
ALPHA = 0.53
HEAVE_RAMP = 60.0  # [s]


def head_offsets(n):
    """Nominal lateral offsets of the heads [m], symmetric about the tow line (+y starboard)."""
    return [(i - (n - 1) / 2.0) * SEPARATION for i in range(n)]


def lead_in_length(y):
    # A little longer than the straight chord: the lead-in bows under its normal drag.
    return round(1.01 * math.hypot(HEAD_SETBACK, y), 1)


def cable_types():
    return {
        "streamer": {"neutrally_buoyant": True, "diameter": 0.05, "tangential_drag": 0.006,
                     "normal_drag": 1.5, "axial_stiffness": 5.0e6},
        "lead_in": {"mass_per_length": 1.4, "diameter": 0.04, "tangential_drag": 0.01,
                    "normal_drag": 1.2, "axial_stiffness": 2.0e8},
        "rope": {"mass_per_length": 0.35, "diameter": 0.02, "tangential_drag": 0.01,
                 "normal_drag": 1.2, "axial_stiffness": 5.0e7},
    }


BIRD = {
    "type": "foil", "span": "horizontal", "area": 0.2,
    "lift_curve": [[-25.0, -1.2], [-15.0, -1.0], [0.0, 0.0], [15.0, 1.0], [25.0, 1.2]],
    "depth_control": {"commanded_depth": DEPTH, "depth_gain": 25.0, "rate_gain": 25.0,
                      "max_deflection": 15.0},
    "drag_coefficient": 0.2, "mass": 12.0, "added_mass": 4.0,
}


def paravane(side):
    """A foil with a vertical span lifting outboard: CL > 0 lifts to starboard of the motion."""
    sign = 1.0 if side == "starboard" else -1.0
    return {
        "type": "foil", "span": "vertical", "angle": sign * 20.0, "area": 70.0,
        "lift_curve": [[-40.0, -0.9], [-28.0, -1.3], [-15.0, -1.0], [0.0, 0.0], [15.0, 1.0], [28.0, 1.3],
                       [40.0, 0.9]],
        "drag_coefficient": 0.25, "mass": 6000.0, "added_mass": 4000.0,
    }


def build(n, current, turn, duration, heave=None, waves=None, sea=None):
    motion = {"type": "schedule", "speed": SPEED, "heading": 0.0,
              "legs": [{"type": "straight", "duration": STRAIGHT},
                       {"type": "turn", "radius": TURN_RADIUS, "angle": 180.0},
                       {"type": "straight"}] if turn else [{"type": "straight"}]}
    if heave:
        motion["heave"] = {"amplitude": heave[0], "period": heave[1], "ramp_time": HEAVE_RAMP}
    nodes = [{"id": "vessel", "type": "ship", "position": [0.0, 0.0, 0.0], "motion": motion}]
    cables = []
    sections = int(round(STREAMER_LENGTH / BIRD_SPACING))
    per_section = int(round(BIRD_SPACING / SEGMENT))
    offsets = head_offsets(n)
    for i, y in enumerate(offsets):
        head = f"head_{i}"
        nodes.append({"id": head, "type": "junction"})
        cables.append({"id": f"lead_in_{i}", "cable_type": "lead_in", "from": "vessel", "to": head,
                       "length": lead_in_length(y), "segments": 30})
        # A short stretch section from the head junction to the first bird, where the streamer
        # proper begins: the birds hold it from its first metre.
        first = f"bird_{i}_0"
        nodes.append({"id": first, **BIRD})
        cables.append({"id": f"stretch_{i}", "cable_type": "streamer", "from": head, "to": first,
                       "length": STRETCH, "segments": 1})
        previous = first
        for k in range(1, sections + 1):
            last = k == sections
            node = f"tail_buoy_{i}" if last else f"bird_{i}_{k}"
            nodes.append({"id": node, "type": "drogue", "drag_coefficient": 1.0, "area": 0.5}
                         if last else {"id": node, **BIRD})
            cables.append({"id": f"streamer_{i}_{k}", "cable_type": "streamer", "from": previous, "to": node,
                           "length": BIRD_SPACING, "segments": per_section})
            previous = node
        if i > 0:
            cables.append({"id": f"separation_{i - 1}_{i}", "cable_type": "rope", "from": f"head_{i - 1}",
                           "to": head, "length": SEPARATION, "segments": 4})
    if n > 1:
        for side, i in (("port", 0), ("starboard", n - 1)):
            pv = f"paravane_{side}"
            nodes.append({"id": pv, **paravane(side)})
            # Abreast of the heads, so that the spread rope pulls the outer head outwards and its
            # lead-in still carries the streamer's drag.
            y = offsets[i] + (SPREAD_ROPE if side == "starboard" else -SPREAD_ROPE)
            cables.append({"id": f"wide_tow_{side}", "cable_type": "rope", "from": "vessel", "to": pv,
                           "length": lead_in_length(y), "segments": 30})
            cables.append({"id": f"spread_rope_{side}", "cable_type": "rope", "from": pv, "to": f"head_{i}",
                           "length": SPREAD_ROPE, "segments": 6})
    env = {"water_density": 1025.0, "gravity": 9.81}
    if current:
        env["current"] = {"velocity": [0.0, current, 0.0]}
    if waves:
        env["waves"] = {"components": [{"amplitude": waves[0], "period": waves[1], "direction": waves[2]}],
                        "ramp_time": HEAVE_RAMP}
    if sea:
        env["waves"] = {"spectrum": {"type": "jonswap", "significant_height": sea[0], "peak_period": sea[1],
                                     "direction": sea[2]}, "ramp_time": HEAVE_RAMP}
    if duration is None:
        # About 2.2 h: the hour straight, the turn (3770 s) and 550 s straight after it.
        duration = 7920.0 if turn else 600.0
    return {
        "$schema": "cablenet.schema.json",
        "name": "seismic_spread" if n == 12 else f"seismic_spread_{n}",
        "description": (
            f"A marine seismic spread: {n} streamers of 6 km (25 m segments, neutrally buoyant, 50 mm) on lead-ins "
            "from the vessel's stern, heads tied by 100 m separation ropes, two paravanes on spread ropes at the "
            "outer heads, birds every 300 m holding 8 m, a tail buoy on every streamer; 2.5 m/s"
            + (f" in a {current} m/s cross-current" if current else "")
            + ("; 1 h straight, a 180 deg line change to starboard on a 3 km radius, straight again" if turn else "")
            + ". Written by scripts/make_seismic_spread.py; docs/seismic-spread.md."),
        "environment": env,
        "cable_types": cable_types(),
        "nodes": nodes,
        "cables": cables,
        "simulation": {"duration": duration, "dt": 1.5, "alpha": ALPHA},
        "output": {"directory": "results/seismic_spread", "shape_interval": 300.0},
    }


def sea_of(parser, option, text, height, least):
    """X,T[,DIR] of --waves or --sea as [X, T, DIR] (DIR 180 by default), or None."""
    if not text:
        return None
    try:
        v = [float(x) for x in text.split(",")]
    except ValueError:
        v = []
    if len(v) == 2:
        v.append(180.0)
    if len(v) != 3 or not v[0] >= least or not v[1] > 0.0:
        parser.error(f"{option} expects {option[2:].upper()} as X,T[,DIR]: {height}, a period > 0 [s], "
                     "a direction [deg]")
    return v


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("out")
    p.add_argument("--streamers", type=int, default=12)
    p.add_argument("--current", type=float, default=0.5, help="cross-current towards +y [m/s]; 0 for none")
    p.add_argument("--no-turn", action="store_true")
    p.add_argument("--duration", type=float)
    p.add_argument("--heave", help="A,T: the stern's heave amplitude [m] and encounter period [s]")
    p.add_argument("--waves", help="A,T[,DIR]: a swell's amplitude [m], period [s] and direction [deg, default 180]")
    p.add_argument("--sea", help="HS,TP[,DIR]: a JONSWAP sea's significant height [m], peak period [s], direction")
    p.add_argument("--scheme", choices=["box", "sdirk3"], default="box",
                   help="the time scheme (docs/model.md 1.1); sdirk3 for a bird's heave at dt 1 s in a seaway")
    p.add_argument("--dt", type=float, help="the time step [s] (default 1.5)")
    a = p.parse_args()
    if a.waves and a.sea:
        p.error("give --waves (a regular swell) or --sea (an irregular sea), not both")
    waves = sea_of(p, "--waves", a.waves, "an amplitude >= 0 [m]", 0.0)
    sea = sea_of(p, "--sea", a.sea, "a significant height > 0 [m]", 1e-300)
    heave = None
    if a.heave:
        try:
            heave = [float(v) for v in a.heave.split(",")]
        except ValueError:
            heave = []
        if len(heave) != 2 or not heave[0] >= 0.0 or not heave[1] > 0.0:
            p.error("--heave expects A,T: an amplitude >= 0 [m] and a period > 0 [s], e.g. 1,10")
    if a.dt is not None and not a.dt > 0.0:
        p.error("--dt expects a time step > 0 [s]")
    spread = build(a.streamers, a.current, not a.no_turn, a.duration, heave, waves, sea)
    if a.scheme != "box":
        spread["simulation"]["scheme"] = a.scheme
    if a.dt is not None:
        spread["simulation"]["dt"] = a.dt
    with open(a.out, "w") as f:
        f.write(dumps(spread))


def dumps(spread):
    """JSON with one node, cable or cable type per line, so that the file reads as a table."""
    one = lambda v: json.dumps(v, separators=(", ", ": "))
    lines = ["{"]
    keys = list(spread)
    for i, k in enumerate(keys):
        v, end = spread[k], "," if i + 1 < len(keys) else ""
        if isinstance(v, list):
            lines.append(f'  "{k}": [')
            lines += [f"    {one(e)}" + ("," if j + 1 < len(v) else "") for j, e in enumerate(v)]
            lines.append("  ]" + end)
        elif isinstance(v, dict) and k == "cable_types":
            lines.append(f'  "{k}": {{')
            lines += [f'    "{t}": {one(e)}' + ("," if j + 1 < len(v) else "") for j, (t, e) in enumerate(v.items())]
            lines.append("  }" + end)
        else:
            lines.append(f'  "{k}": {one(v)}{end}')
    lines.append("}")
    return "\n".join(lines) + "\n"


if __name__ == "__main__":
    main()
