"""What the sample-trajectory scripts of examples/data share: the moving joints of a URDF
with their limits, the limit check, and the CSV writer. Python 3 standard library only."""
import os
import xml.etree.ElementTree as ET


def moving_joints(urdf_path):
    """Names and limits (lower, upper, velocity) of the moving joints that have coordinates
    of their own, in document order (a <mimic> joint follows its source and has no column);
    a limit the URDF leaves out is infinite."""
    joints = []
    for joint in ET.parse(urdf_path).getroot().iter("joint"):
        if joint.get("type") == "fixed" or joint.find("parent") is None or joint.find("mimic") is not None:
            continue  # fixed and mimic joints; <joint name=...> references inside <transmission>
        limit = joint.find("limit")
        get = (lambda key, default: default) if limit is None else limit.get
        joints.append((joint.get("name"), float(get("lower", "-inf")), float(get("upper", "inf")),
                       float(get("velocity", "inf"))))
    return joints


def limit_violation(joint, q, dq, t):
    """None if q and dq respect joint = (name, lower, upper, velocity), else the message."""
    name, lower, upper, velocity = joint
    if lower <= q <= upper and abs(dq) <= velocity:
        return None
    return f"joint {name} leaves its limits at t = {t}: q = {q}, dq = {dq}"


def write_csv(path, header, rows):
    """Writes the header and rows with repr(float) (the shortest round-trip form, at most 17
    significant digits; -0.0 as 0.0) and prints what it wrote."""
    with open(path, "w", newline="\n") as out:
        out.write(",".join(header) + "\n")
        for row in rows:
            out.write(",".join(repr(float(x) + 0.0) for x in row) + "\n")  # + 0.0: no "-0.0"
    print(f"wrote {os.path.relpath(path)}: {len(rows)} rows, {len(header)} columns")
