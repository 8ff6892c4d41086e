"""Design -> firmware: the flight code's parameter block as a generated, labelled C header.

The header holds one ``static const oc_flight_params`` initialiser, written field by field from the very
struct the simulator flies (:attr:`omnicopter.controllers.FlightController.c_params`, already in single
precision), so the firmware flies exactly the numbers that were simulated. Floats are printed with nine
significant digits, which round-trips every single-precision value.

Text from the user (the vehicle's name, its file's path, the command line) goes into the headers' comments only,
through :func:`c_comment_text`: it can neither close the comment nor start a line of its own, so a file can never
put code or a preprocessor directive into the firmware.
"""

from __future__ import annotations

import re

from . import __version__
from ._core import ffi, lib
from .laws import LAWS, c_constant

LAW_NAMES = {getattr(lib, c_constant(law)): c_constant(law) for law in LAWS}


def c_comment_text(text: str) -> str:
    """``text`` made safe inside a C block comment, on one line: printable ASCII kept (a backslash doubled), every
    other character written as an escape (``\\n``, ``\\x07``, ``\\u00e8``), and the sequences that end or nest a
    comment or make a trigraph (``*/``, ``/*``, ``??``) broken by a backslash. Plain names and paths come out as
    they went in. (The result must not be put right after a ``*`` or before a ``/`` of the comment itself.)"""
    named = {"\n": "\\n", "\r": "\\r", "\t": "\\t", "\\": "\\\\"}
    out = []
    for ch in text:
        code = ord(ch)
        if ch in named:
            out.append(named[ch])
        elif 0x20 <= code < 0x7F:
            out.append(ch)
        elif code < 0x100:
            out.append(f"\\x{code:02x}")
        elif code < 0x10000:
            out.append(f"\\u{code:04x}")
        else:
            out.append(f"\\U{code:08x}")
    safe = "".join(out)
    while "*/" in safe or "/*" in safe or "??" in safe:
        safe = safe.replace("*/", "*\\/").replace("/*", "/\\*").replace("??", "?\\?")
    return safe


#: The generated header's own guard (the default), the one name of the project's namespaces a guard may take.
DEFAULT_GUARD = "OC_PARAMS_GENERATED_H"
#: A guard: upper-case letters, digits and underscores, starting with a letter and ending in ``_H``, as the C code's
#: own guards are. (A leading underscore and upper-case letter or a double underscore is the implementation's; a
#: keyword, a type or a variable is lower case.)
_GUARD = re.compile(r"[A-Z][A-Z0-9_]*_H")
#: Prefixes a guard may not have: the C code's and MAVLink's namespaces (their headers' guards, OC_FLIGHT_H among
#: them, and macros: a guard that is one of them would skip that header or redefine its macro), and the macro names
#: the C standard reserves for its headers (E + a digit or letter: errno.h; LC_, SIG, SIG_, FE_, PRI, SCN, ATOMIC_,
#: MEMORY_ORDER_, TIME_).
_RESERVED_GUARD = re.compile(
    r"OC_|MAVLINK_|E[0-9A-Z]|LC_[A-Z]|SIG[A-Z_]|FE_[A-Z]|PRI[A-Z]|SCN[A-Z]|ATOMIC_|MEMORY_ORDER_|TIME_"
)


def _guard(guard) -> str:
    """``guard`` if the header may take it as its include guard: a string of the form of the C code's guards
    (``[A-Z][A-Z0-9_]*_H``), outside the names the C code, MAVLink and the C standard use; ValueError (TypeError for
    a guard that is not a string) naming it otherwise."""
    if not isinstance(guard, str):
        raise TypeError(f"guard must be a string (a C identifier ending in _H), got {type(guard).__name__}")
    if guard != DEFAULT_GUARD and (not _GUARD.fullmatch(guard) or _RESERVED_GUARD.match(guard)):
        raise ValueError(
            f"guard must be a C identifier of upper-case letters, digits and underscores ending in _H (e.g. "
            f"{DEFAULT_GUARD}), starting with a letter and not with OC_ or MAVLINK_ (the C code's names: its "
            f"headers' guards and macros) or a prefix the C standard reserves (E + a letter or digit, LC_, SIG, "
            f"FE_, PRI, SCN, ATOMIC_, MEMORY_ORDER_, TIME_), got {guard!r:.60}"
        )
    return guard


def _literal(value, ctype) -> str:
    kind = ctype.cname
    if kind in ("float", "double", "oc_real"):
        text = f"{float(value):.9g}"
        if "e" not in text and "." not in text and "inf" not in text and "nan" not in text:
            text += ".0"
        return text + "f"
    return str(int(value))


def _emit(cdata, ctype, indent: int) -> list[str]:
    pad = "    " * indent
    lines = []
    for name, field in ctype.fields:
        value = getattr(cdata, name)
        ftype = field.type
        if ftype.kind == "struct":
            lines.append(f"{pad}.{name} = {{")
            lines += _emit(value, ftype, indent + 1)
            lines.append(f"{pad}}},")
        elif ftype.kind == "array":
            lines.append(f"{pad}.{name} = {_array(value, ftype)},")
        else:
            literal = LAW_NAMES.get(int(value), str(value)) if name == "law" else _literal(value, ftype)
            lines.append(f"{pad}.{name} = {literal},")
    return lines


def _array(value, ftype) -> str:
    item = ftype.item
    if item.kind == "array":
        return "{" + ", ".join(_array(value[i], item) for i in range(ftype.length)) + "}"
    return "{" + ", ".join(_literal(value[i], item) for i in range(ftype.length)) + "}"


def flight_params_header(controller, command: str, guard: str = DEFAULT_GUARD) -> str:
    """C header text for ``controller`` (:class:`~omnicopter.controllers.FlightController`); ``command`` (the
    command line that made it), the vehicle's name and its file's path are written into the header's comment
    through :func:`c_comment_text`. ``guard``, the header's include guard, is refused (ValueError naming it) unless
    it is of the form ``[A-Z][A-Z0-9_]*_H`` outside the names the C code and the C standard use (see
    :func:`_guard`): any other name could skip a header, redefine a macro or be a keyword."""
    v, g = controller.vehicle, controller.gains
    guard = _guard(guard)
    head = [
        f"/* Generated by omnicopter {__version__}: {c_comment_text(command)}",
        " * Do not edit: regenerate with that command (tests/test_firmware.py checks it is current).",
        f" * Vehicle: {c_comment_text(v.name)} ({c_comment_text(v.source_file or v.name)}), mass {v.mass_kg:g} kg,"
        f" inertia {list(v.inertia_kg_m2)} kg m^2.",
        f" * Controller: {controller.law}; position loop kp {list(g.pos_kp)}, kd {list(g.pos_kd)};",
        f" * PD kp {[round(x, 6) for x in g.pd_kp]}, kd {[round(x, 6) for x in g.pd_kd]}"
        " (equivalent to the LQR design).",
        f" * Loops: attitude {controller.attitude_hz:g} Hz, position {controller.position_hz:g} Hz.",
        f" * Estimator: {controller.estimator.to_dict()}.",
        " */",
        f"#ifndef {guard}",
        f"#define {guard}",
        "",
        '#include "oc_flight.h"',
        "",
        f"#define OC_GEN_ATTITUDE_HZ {int(round(controller.attitude_hz))}",
        f"#define OC_GEN_POSITION_HZ {int(round(controller.position_hz))}",
        "",
        "static const oc_flight_params OC_FLIGHT_PARAMS = {",
    ]
    body = _emit(controller.c_params[0], ffi.typeof("oc_flight_params"), 1)
    return "\n".join(head + body + ["};", "", f"#endif /* {guard} */", ""])


def _struct_initialiser(cdata, ctype) -> str:
    parts = []
    for name, field in ctype.fields:
        value = getattr(cdata, name)
        if field.type.kind == "struct":
            parts.append("{" + _struct_initialiser(value, field.type) + "}")
        elif field.type.kind == "array":
            parts.append(_array(value, field.type))
        else:
            parts.append(_literal(value, field.type))
    return ", ".join(parts)


#: Ticks per part of a recorded flight's input table (a part is 128 bytes a tick: 200 keep it under 32 KiB).
REC_CHUNK = 200


def recorded_flight_header(record, count: int, command: str, armed: bool = True) -> str:
    """C header with ``count`` ticks of the flight code's recorded inputs (sensors, reference) and the
    outputs the simulator's build produced, for replay on a target (firmware/bench); ``armed``: whether the
    flight started armed (in the air) or disarmed (the supervisor's arming is part of the replay)."""
    lines = [
        f"/* Generated by omnicopter {__version__}: {c_comment_text(command)}",
        " * The flight code's inputs and outputs over consecutive attitude ticks of a simulated flight (IMU mode),",
        " * replayed on the firmware targets by firmware/bench/replay.c. OC_REC_STORAGE puts the table in flash on",
        " * the AVR (PROGMEM). */",
        "#ifndef OC_RECORDED_FLIGHT_H",
        "#define OC_RECORDED_FLIGHT_H",
        "",
        '#include "oc_flight.h"',
        "",
        "#ifndef OC_REC_STORAGE",
        "#define OC_REC_STORAGE",
        "#endif",
        "",
        "typedef struct {",
        "    oc_flight_sensors sensors;",
        "    oc_fc_reference ref;",
        "} oc_rec_input;",
        "",
        f"#define OC_REC_N {count}",
        f"#define OC_REC_ARMED {int(armed)} /* the flight starts armed (in the air) or disarmed */",
        "",
        f"/* In parts of {REC_CHUNK} ticks: avr-gcc allows no object of 32 KiB or more. */",
        f"#define OC_REC_CHUNK {REC_CHUNK}",
    ]
    s_type, r_type = ffi.typeof("oc_flight_sensors"), ffi.typeof("oc_fc_reference")
    parts = list(range(0, count, REC_CHUNK)) or [0]
    for k, first in enumerate(parts):
        last = min(first + REC_CHUNK, count)
        lines.append(f"static const oc_rec_input OC_REC_INPUTS_{k}[{max(1, last - first)}] OC_REC_STORAGE = {{")
        for i in range(first, last):
            lines.append(
                "    {{"
                + _struct_initialiser(record[i].sensors, s_type)
                + "}, {"
                + _struct_initialiser(record[i].ref, r_type)
                + "}},"
            )
        lines.append("};")
    lines += [
        "static const oc_rec_input *const OC_REC_PARTS[] = {"
        + ", ".join(f"OC_REC_INPUTS_{k}" for k in range(len(parts)))
        + "};",
        "#define OC_REC_INPUT(i) (&OC_REC_PARTS[(i) / OC_REC_CHUNK][(i) % OC_REC_CHUNK])",
        "",
        "/* Pulse widths the simulator's (host) build of the flight code commanded, tick by tick: five ESCs, then",
        " * three tilt servos. */",
        "static const uint16_t OC_REC_PWM_US[OC_REC_N][8] OC_REC_STORAGE = {",
    ]
    for i in range(count):
        out = record[i].out
        values = [int(out.pwm_us[k]) for k in range(5)] + [int(out.servo_us[k]) for k in range(3)]
        lines.append("    {" + ", ".join(map(str, values)) + "},")
    lines += ["};", "", "#endif", ""]
    return "\n".join(lines)
