"""cricket_msgs as Jazzy sees it: the copies of the standard definitions in msgs/std/ are the
Jazzy wheels' own files, and rclpy's generated cricket_msgs types have the fields (names,
types, order) that the Rust structs are checked against (msgs/tests)."""
import importlib
import os
import re
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
STD = REPO / "msgs" / "std"
VENV_SHARE = Path(os.environ.get("VIRTUAL_ENV", REPO / ".venv")) / "share"

STD_FILES = sorted(STD.glob("*/msg/*.msg"))
OUR_FILES = sorted((REPO / "msgs" / "msg").glob("*.msg"))


def test_there_are_definitions():
    assert len(STD_FILES) >= 20 and len(OUR_FILES) == 7


@pytest.mark.parametrize("path", STD_FILES, ids=lambda p: f"{p.parts[-3]}/{p.stem}")
def test_standard_definitions_are_jazzys(path):
    jazzy = VENV_SHARE / path.parts[-3] / "msg" / path.name
    assert jazzy.exists(), f"{jazzy} not in the Jazzy wheels"
    assert path.read_text() == jazzy.read_text(), f"{path} differs from Jazzy's {jazzy}"


# .msg primitive -> rclpy's get_fields_and_field_types() spelling.
PRIM = {"float64": "double", "float32": "float", "bool": "boolean", "byte": "octet"}


def msg_fields(text, package):
    out = []
    for line in text.splitlines():
        line = line.split("#")[0].strip()
        if not line or "=" in line:
            continue
        ty, name = line.split()[:2]
        m = re.match(r"^([\w/]+)(\[\d*\])?$", ty)
        base, arr = m.group(1), m.group(2) or ""
        if "/" not in base and base not in PRIM and not re.match(r"^(u?int\d+|string)$", base):
            base = f"{package}/{base}"
        base = PRIM.get(base, base)
        if arr == "[]":
            out.append((name, f"sequence<{base}>"))
        elif arr:
            out.append((name, f"{base}{arr}"))
        else:
            out.append((name, base))
    return out


@pytest.mark.parametrize("path", OUR_FILES, ids=lambda p: p.stem)
def test_rclpy_types_have_the_msg_fields(path):
    cls = getattr(importlib.import_module("cricket_msgs.msg"), path.stem)
    got = list(cls.get_fields_and_field_types().items())
    assert got == msg_fields(path.read_text(), "cricket_msgs")


def msg_constants(text):
    """{NAME: value} of a .msg's integer constants."""
    out = {}
    for line in text.splitlines():
        m = re.match(r"^\s*u?int\d+\s+(\w+)\s*=\s*(-?\d+)", line.split("#")[0])
        if m:
            out[m.group(1)] = int(m.group(2))
    return out


@pytest.mark.parametrize("path", OUR_FILES, ids=lambda p: p.stem)
def test_rclpy_types_have_the_msg_constants(path):
    """The codes a program branches on (LocomotionMode.TRIGGER_*, STOP_*, ...) are rclpy's too."""
    cls = getattr(importlib.import_module("cricket_msgs.msg"), path.stem)
    want = msg_constants(path.read_text())
    assert want or path.stem in ("MotorStates", "StepDescription"), "no constants parsed"
    assert {name: getattr(cls, name, None) for name in want} == want
