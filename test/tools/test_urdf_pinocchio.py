#!/usr/bin/env python3
"""The exported URDF, loaded by an independent dynamics library (Pinocchio), gives the same
M, h, G, energies and point positions as model-eval, at random states and payloads.

The rotors travel in the URDF as Drake's transmission extension (drake:gear_ratio,
drake:rotor_inertia). Pinocchio's URDF parser does not read them, so this check reads them from
the XML and sets Pinocchio's model.armature = N^2 J on those joints (it says so if a future
parser fills armature itself); CRBA adds the armature to M's diagonal and the kinetic energy
counts it. Friction (URDF <dynamics>) is read by the parser but used by none of these
algorithms; the model's friction is checked by the model's own tests."""

import json
import subprocess
import sys
import xml.etree.ElementTree as ET

import numpy as np
import pinocchio as pin

JOINTS = ["stance_ankle", "stance_knee", "stance_hip", "swing_hip", "swing_knee", "shoulder", "elbow"]


DRAKE = "{http://drake.mit.edu}"


def reflected_inertia_by_joint(urdf):
    """{joint name: N^2 J} from the URDF's transmissions."""
    out = {}
    for t in ET.fromstring(urdf).findall("transmission"):
        joint = t.find("joint").get("name")
        actuator = t.find("actuator")
        n = float(actuator.find(DRAKE + "gear_ratio").get("value"))
        j = float(actuator.find(DRAKE + "rotor_inertia").get("value"))
        out[joint] = n * n * j
    return out


def set_armature(model, urdf, said):
    reflected = reflected_inertia_by_joint(urdf)
    assert len(reflected) == 6, reflected
    if np.any(model.armature != 0) and not said:
        print("note: the URDF parser filled model.armature itself; it is overwritten from the transmissions")
    armature = np.zeros(model.nv)
    for joint, value in reflected.items():
        armature[model.idx_vs[model.getJointId(joint)]] = value
    model.armature = armature


def main(bin_dir):
    rng = np.random.default_rng(7)
    worst = 0.0
    for trial in range(20):
        payload = float(rng.uniform(0.0, 0.4))
        urdf = subprocess.run(
            [f"{bin_dir}/export-urdf", "--payload-kg", repr(payload)], check=True, capture_output=True, text=True
        ).stdout
        model = pin.buildModelFromXML(urdf)
        set_armature(model, urdf, trial > 0)
        data = model.createData()
        assert model.nq == 7, model.nq
        order = [model.idx_qs[model.getJointId(n)] for n in JOINTS]
        q_file = rng.uniform(-1.2, 1.2, 7)
        v_file = rng.uniform(-3.0, 3.0, 7)
        q = np.zeros(7)
        v = np.zeros(7)
        q[order] = q_file
        v[order] = v_file
        out = subprocess.run(
            [
                f"{bin_dir}/model-eval",
                "--payload-kg",
                repr(payload),
                "--q",
                ",".join(repr(float(x)) for x in q_file),
                "--qd",
                ",".join(repr(float(x)) for x in v_file),
            ],
            check=True,
            capture_output=True,
            text=True,
        ).stdout
        ours = json.loads(out)
        M = pin.crba(model, data, q)
        M = np.triu(M) + np.triu(M, 1).T
        h = pin.rnea(model, data, q, v, np.zeros(7))
        G = pin.computeGeneralizedGravity(model, data, q)
        pin.forwardKinematics(model, data, q)
        pin.updateFramePlacements(model, data)
        errors = {
            "M": np.abs(M[np.ix_(order, order)] - np.array(ours["M"]).reshape(7, 7)).max(),
            "h": np.abs(h[order] - np.array(ours["h"])).max(),
            "G": np.abs(G[order] - np.array(ours["G"])).max(),
            # Pinocchio's kinetic energy counts the armature (v^T M v / 2 with CRBA's M).
            "T": abs(pin.computeKineticEnergy(model, data, q, v) - ours["kinetic_energy"]),
            "V": abs(pin.computePotentialEnergy(model, data, q) - ours["potential_energy"]),
            "hand": np.abs(data.oMf[model.getFrameId("payload")].translation - ours["hand_position"]).max(),
            "swing_toe": np.abs(
                data.oMf[model.getFrameId("swing_toe")].translation - ours["swing_foot_position"]
            ).max(),
        }
        worst = max(worst, max(errors.values()))
        for name, err in errors.items():
            if err > 1e-9:
                print(f"FAIL trial {trial} payload {payload:.3f}: {name} differs by {err:.3e}")
                return 1
    print(f"pinocchio {pin.__version__}: 20 random states (rotors as armature), worst difference {worst:.3e}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
