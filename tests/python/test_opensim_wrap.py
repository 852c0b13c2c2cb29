"""Cross-check of wrapped muscle paths against OpenSim 4.6: lengths and moment arms of the arm26
muscles, of MoBL-ARMS 41's seven elbow muscles and of its eleven muscles that wrap over a
WrapTorus, at poses drawn over the elbow's range (and the shoulder's, forearm's and wrist's),
where the paths wrap and unwrap. Both sides read the whole packaged MoBL-ARMS 41 file.

Our values come from `examples/path_lengths.rs` (our reader, kinematics and wrapping on the same
.osim); every coordinate is set explicitly on both sides (OpenSim's without enforcing its
constraints), so both evaluate the same pose.

Moment arms are compared with the central difference −(l(q + h) − l(q − h))/2h of OpenSim's
lengths, not with OpenSim's `computeMomentArm`: that one is the virtual work of the tension with
the tangent points held on their surfaces, which is not −∂l/∂q for OpenSim's wrapping (its
tangent points are heuristic, not where the length is stationary); on arm26's TRIlong, with two
wraps active, it differs from the difference by up to 4 mm. Ours are the same central difference
of our lengths (`aviator_neck::muscle::path::WRAP_DIFFERENCE_STEP`, h = 1e-6), so the two agree
when the lengths agree, including where a length's heuristics switch.

With several wraps (arm26's TRIlong has three), OpenSim measures straight segments to where a
tangent point was when its position in ground was first cached in the state, not to where a
later pass moved it (`aviator_neck::muscle::wrap::WrappedPath`); ours does the same, which is
what makes TRIlong agree (without it, by up to 4.6 mm).
"""

import json
import pathlib
import random
import subprocess
import sys
import xml.etree.ElementTree as ET

import opensim

from neck_tools import ROOT

TOL_LENGTH = 1e-6  # m
TOL_MOMENT_ARM = 1e-6  # m
H = 1e-6  # rad, as WRAP_DIFFERENCE_STEP
# A one-sided difference of OpenSim's length above this (m per rad; no arm muscle's moment arm
# comes near) marks a jump of the length within the difference's stencil.
JUMP = 1.0
ARM26 = ROOT / "data" / "arm26" / "arm26.osim"
MOBL = ROOT / "data" / "mobl-arms-41" / "MOBL_ARMS_41.osim"
ELBOW_MUSCLES = ["TRIlong", "TRImed", "TRIlat", "BIClong", "BICshort", "BRD", "BRA"]


def our_values(osim: pathlib.Path, names, poses, tmp: pathlib.Path):
    path = tmp / "poses.csv"
    path.write_text(",".join(names) + "\n" + "".join(",".join(repr(v) for v in p) + "\n" for p in poses))
    cmd = ["cargo", "run", "--release", "--quiet", "--example", "path_lengths", "--", str(osim), str(path)]
    out = subprocess.run(cmd, cwd=ROOT, check=True, capture_output=True, text=True).stdout
    return json.loads(out)


def compare(osim: pathlib.Path, varied, muscles, tmp: pathlib.Path, n_random=40, grid=None):
    model = opensim.Model(str(osim))
    state = model.initSystem()
    coords = model.getCoordinateSet()
    names = [coords.get(i).getName() for i in range(coords.getSize())]
    base = [coords.get(i).getValue(state) for i in range(coords.getSize())]
    rng = random.Random(11)
    poses = []
    for _ in range(n_random):
        p = list(base)
        for n in varied:
            c = coords.get(n)
            p[names.index(n)] = rng.uniform(c.getRangeMin(), c.getRangeMax())
        poses.append(p)
    # The elbow swept finely at the default shoulder: wraps switch on and off along it.
    elbow, steps = grid
    c = coords.get(elbow)
    for k in range(steps + 1):
        p = list(base)
        p[names.index(elbow)] = c.getRangeMin() + (c.getRangeMax() - c.getRangeMin()) * k / steps
        poses.append(p)
    ours = our_values(osim, names, poses, tmp)

    def length(muscle, pose):
        for n, v in zip(names, pose):
            coords.get(n).setValue(state, v, False)
        model.realizePosition(state)
        return model.getMuscles().get(muscle).getLength(state)

    def wraps(muscle):
        """Whether OpenSim's current path has tangent points (at the state just realized)."""
        path = opensim.GeometryPath.safeDownCast(model.getMuscles().get(muscle).getPath())
        current = path.getCurrentPath(state)
        return any(opensim.PathWrapPoint.safeDownCast(current.get(i)) is not None for i in range(current.getSize()))

    worst = {"length": 0.0, "moment_arm": 0.0}
    jumps = 0
    seen = {mu: set() for mu in muscles}
    for p, report in zip(poses, ours):
        rows = {r["name"]: r for r in report}
        for mu in muscles:
            row = rows[mu]
            l0 = length(mu, p)
            d = abs(l0 - row["length"])
            seen[mu].add(wraps(mu))
            worst["length"] = max(worst["length"], d)
            assert d < TOL_LENGTH, f"{osim.name} {mu} at {p}: length differs by {d:.3e} m"
            for n in varied:
                i = names.index(n)
                plus, minus = list(p), list(p)
                plus[i] += H
                minus[i] -= H
                lp, lm = length(mu, plus), length(mu, minus)
                fd = -(lp - lm) / (2 * H)
                # OpenSim's wrapped length jumps where a heuristic switches (the multi-wrap
                # iteration count, the wrap order); across a jump the difference is no moment arm
                # and the two sides' lengths, equal to ~1e-11 m, give differences that are not.
                if max(abs(lp - l0), abs(l0 - lm)) > JUMP * H:
                    jumps += 1
                    continue
                d = abs(fd - row["moment_arm"][n])
                worst["moment_arm"] = max(worst["moment_arm"], d)
                assert d < TOL_MOMENT_ARM, f"{osim.name} {mu} about {n} at {p}: {row['moment_arm'][n]} vs {fd}"
    switching = sorted(mu for mu, states in seen.items() if len(states) == 2)
    checked = len(poses) * len(muscles) * len(varied)
    print(
        f"{osim.name}: worst differences over {len(poses)} poses: {worst}; wrap on and off: {switching}; "
        f"moment arms skipped at a jump of OpenSim's length: {jumps} of {checked}",
        file=sys.stderr,
    )
    # Jumps are rare: a test that skipped most moment arms would test nothing.
    assert jumps <= checked // 100, f"{jumps} of {checked} moment arms straddle a jump"
    return worst, switching


def test_arm26_paths_match_opensim(tmp_path):
    _, switching = compare(
        ARM26,
        ["r_shoulder_elev", "r_elbow_flex"],
        ["TRIlong", "TRIlat", "TRImed", "BIClong", "BICshort", "BRA"],
        tmp_path,
        grid=("r_elbow_flex", 200),
    )
    # The poses cross wrap on/off transitions.
    assert {"TRIlong", "TRIlat", "TRImed"} <= set(switching), switching


def test_mobl_elbow_paths_match_opensim(tmp_path):
    """The seven elbow muscles on the whole MoBL-ARMS 41 file (both sides read it unchanged)."""
    _, switching = compare(
        MOBL,
        ["elbow_flexion", "pro_sup", "shoulder_elv", "elv_angle", "shoulder_rot"],
        ELBOW_MUSCLES,
        tmp_path,
        grid=("elbow_flexion", 130),
    )
    assert len(switching) >= 3, switching


def torus_muscles():
    """The muscles of MoBL-ARMS 41 whose paths wrap over a WrapTorus (with their other wraps)."""
    root = ET.parse(MOBL).getroot()
    tori = {w.get("name") for w in root.iter("WrapTorus")}
    forces = root.find("Model/ForceSet/objects")
    return [
        f.get("name")
        for f in forces
        if f.tag.endswith("Muscle") and any(w.findtext("wrap_object") in tori for w in f.iter("PathWrap"))
    ]


def test_mobl_torus_paths_match_opensim(tmp_path):
    """Every muscle that wraps over one of MoBL-ARMS 41's eleven tori (shoulder, forearm and
    finger extensors), over the shoulder, elbow, forearm and wrist, the wrist swept finely."""
    muscles = torus_muscles()
    assert len(muscles) == 11, muscles
    _, switching = compare(
        MOBL,
        ["shoulder_elv", "elv_angle", "shoulder_rot", "elbow_flexion", "pro_sup", "deviation", "flexion"],
        muscles,
        tmp_path,
        n_random=60,
        grid=("flexion", 120),
    )
    assert len(switching) >= 2, switching
