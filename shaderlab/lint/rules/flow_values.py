"""The abstract values of the lighting data-flow pass (shaderlab.lint.rules.flow).

A ``Value`` says which interpolated inputs an expression still carries without ``normalize``,
whether it may be negative because it comes from an unclamped ``dot``, whether it is known to be
>= 0, which way it points relative to the light, and what it is (``kind``: a position, a normal,
a direction, a light vector), from the operations that made it or else the name it is stored
under, never from names further upstream; ``join`` merges the values of two branches.
"""
from __future__ import annotations

from collections.abc import Iterable
from typing import NamedTuple

from shaderlab.glsl.ast import Node


class Value(NamedTuple):  # a NamedTuple: _replace is several times faster than dataclasses.replace
    raw: frozenset[str] = frozenset()  # interpolated inputs carried without normalize()
    dot_line: int | None = None  # line of an unclamped dot() this value may carry (may be < 0)
    dot_symbols: frozenset[str] = frozenset()  # the symbols that dot() was taken of
    nonneg: bool = False
    toward: int = 0  # +1 points toward the light, -1 away, 0 unknown
    symbols: frozenset[str] = frozenset()
    normal_w1: bool = False  # vec4(<a normal>, 1.0)
    normal_matrix: bool = False  # named as one (is_normal_matrix_name), or transpose(inverse(m))
    constant: float | None = None
    bound: float | None = None  # |value| <= bound where known: 1 for a dot of unit vectors
    kind: str = ""  # POSITION, NORMAL, DIRECTION, LIGHT or "" (unknown)
    lit: bool = False  # the dot at dot_line is N.L (a normal with a light vector)
    cosine: bool = False  # the dot at dot_line is of two directions (N.L, N.H, R.V): a cosine
    angle_of: str | None = None  # acos() of this local: angle < cutoff bounds it
    constant_vector: bool = False  # a literal vec3(0.299, 0.587, 0.114)
    # Colours scaled by an unclamped N.L, reported when they reach an output: (line of the
    # product, line of the dot, the local whose sign decides it or ""); a guard on that local
    # (if (d > 0.01)) clears its entries on the paths where it is positive.
    unclamped: frozenset[tuple[int, int, str]] = frozenset()

    def join(self, other: Value) -> Value:
        return Value(self.raw | other.raw, self.dot_line or other.dot_line,
                     self.dot_symbols | other.dot_symbols, self.nonneg and other.nonneg,
                     self.toward if self.toward == other.toward else 0, self.symbols | other.symbols,
                     self.normal_w1 or other.normal_w1, self.normal_matrix and other.normal_matrix,
                     self.constant if self.constant == other.constant else None,
                     None if self.bound is None or other.bound is None else max(self.bound, other.bound),
                     self.kind if self.kind == other.kind else "",
                     (self.lit and self.dot_line is not None) or (other.lit and other.dot_line is not None),
                     (self.cosine and self.dot_line is not None)
                     or (other.cosine and other.dot_line is not None),
                     None, False, self.unclamped | other.unclamped)

    @property
    def may_be_negative(self) -> bool:
        return self.dot_line is not None and not self.nonneg

    @property
    def negative_cosine(self) -> bool:
        """A cosine of two directions that may be < 0 (a luma weight or an SDF's dot is not)."""
        return self.may_be_negative and self.cosine


class Event(NamedTuple):
    code: str
    line: int | None
    message: str


POSITION, NORMAL, DIRECTION, LIGHT, COLOUR = "position", "normal", "direction", "light", "colour"
_SHORT = {"n": NORMAL, "nn": NORMAL, "nrm": NORMAL, "norm": NORMAL, "l": LIGHT, "s": "",
          "p": POSITION, "v": DIRECTION, "e": DIRECTION, "h": DIRECTION, "r": DIRECTION,
          "i": DIRECTION}
_POSITION_WORDS = ("pos", "vertex", "vert", "point", "world", "eyecoord", "fragcoord")
_DIRECTION_WORDS = ("dir", "eye", "view", "ray", "incident", "half", "tolamp", "tocam", "tangent")
_COLOUR_WORDS = ("color", "colour", "rgb", "albedo", "tint", "diffuse", "specular", "ambient")


def kind_of_name(name: str) -> str:
    """What a vector is by its own name: ``vNormal`` a normal, ``FragPos`` a position, ``lightDir``
    a light vector (``lightPos`` is a position, ``lightColor`` a colour), ``V`` a direction; ""
    when the name says nothing."""
    low = name.lower().rsplit(".", 1)[-1]
    if low in _SHORT:
        return _SHORT[low]
    if "normal" in low or low.endswith("norm") or low.startswith("norm"):
        return NORMAL
    if any(word in low for word in _POSITION_WORDS) and "dir" not in low:
        return POSITION
    if any(word in low for word in _COLOUR_WORDS):
        return COLOUR
    if "light" in low or "lamp" in low:
        return LIGHT
    return DIRECTION if any(word in low for word in _DIRECTION_WORDS) else ""


def is_normal_matrix_name(name: str) -> bool:
    """A matrix whose name says it is a normal matrix or an inverse transpose: ``normalMatrix``,
    ``NormMat``, ``worldIT`` / ``modelView_IT`` (Ogre's and other engines' suffix for one),
    ``inverseTransposeWorld``."""
    own = name.rsplit(".", 1)[-1]
    low = own.lower().replace("_", "")
    return ("norm" in low or "inversetranspose" in low or "invtrans" in low
            or own.endswith("_IT") or (own.endswith("IT") and len(own) > 2 and own[-3].islower()))


def mentions_light(symbols: Iterable[str]) -> bool:
    return any("light" in s.lower() for s in symbols)


def sum_kind(left: str, right: str) -> str:
    """A point plus a vector is a point (``position + normal * k``); vectors add to a vector."""
    if POSITION in (left, right):
        return POSITION if (left, right) != (POSITION, POSITION) else ""
    return left if left == right else ""


def difference_kind(left: str, right: str) -> str:
    """A point minus a point is a direction; a point minus a vector is a point."""
    if left == POSITION:
        return DIRECTION if right == POSITION else POSITION
    return left if left == right else ""


def _directional(value: Value) -> bool:
    return value.kind in (NORMAL, DIRECTION, LIGHT) or value.toward != 0


def is_cosine(args: list[Value]) -> bool:
    """dot() of directions or normals: one of them known to be one, neither a position (an SDF's
    dot(p, n)) and neither a constant vector (a luma weight)."""
    return (len(args) == 2 and any(_directional(a) for a in args)
            and all(a.kind != POSITION and not a.constant_vector for a in args))


def is_light_dot(args: list[Value]) -> bool:
    """N.L: a normal with a light vector (pointing either way), not a luma weight or a clip w."""
    if len(args) != 2:
        return False
    first, second = args
    return any((b.kind == LIGHT or b.toward != 0) and a.kind in (NORMAL, "") and not a.constant_vector
               for a, b in ((first, second), (second, first)))


def union(values: Iterable[Value]) -> Value:
    values = list(values)
    if not values:
        return Value()
    result = values[0]
    for value in values[1:]:
        result = result.join(value)
    nonneg = all(v.nonneg for v in values)
    return result if result.nonneg == nonneg else result._replace(nonneg=nonneg)


def offset(left: Value, right: Value, result: Value) -> Value:
    """c +/- x with x bounded by |x| <= c is >= 0: no longer a possibly negative dot product."""
    for constant, other in ((left.constant, right), (right.constant, left)):
        if constant is not None and other.bound is not None and constant >= other.bound \
                and other.dot_line is not None:
            return result._replace(nonneg=True, dot_line=None)
    return result


def product_bound(args: list[Value]) -> float | None:
    bound = 1.0
    for arg in args:
        size = abs(arg.constant) if arg.constant is not None else arg.bound
        if size is None:
            return None
        bound *= size
    return bound


def constant_of(node: Node) -> float | None:
    if node.text != "Constant:" or len(node.children) != 1:
        return None
    text = node.children[0].text.split(" ")[0]
    try:
        return float(text)
    except ValueError:
        return None
