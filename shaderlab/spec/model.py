"""The parsed spec: frozen records, no I/O. Built by shaderlab.spec.loader."""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from shaderlab.glsl.stages import Stage
from shaderlab.spec.domains import Domain
from shaderlab.spec.expressions import Expression

# Matrices in a spec are written as lists of ROWS in the mathematical convention (column vectors,
# p' = M @ p, as the lecture and glm write them); shaderlab transposes them for GL's column-major
# upload. This is the only place the convention is stated; everything downstream follows it.
MATRIX_CONVENTION = "rows, column vectors (p' = M @ p)"

DEFAULT_SAMPLES = 64
DEFAULT_SEED = 0


@dataclass(frozen=True)
class Value:
    """Where one named value (a uniform member or an input) comes from."""

    name: str
    line: int
    constant: np.ndarray | None = None  # the value, shape (*shape)
    expression: Expression | None = None  # derived from other values
    domain: Domain | None = None  # sampled per case
    preset: str | None = None  # set by a material preset: dropped when the shader lacks the member
    boolean: bool = False  # a lone true/false (1.0/0.0): for a bool uniform only

    @property
    def depends_on(self) -> frozenset[str]:
        if self.expression is not None:
            return self.expression.names
        if self.domain is not None:
            return frozenset(self.domain.depends_on)
        return frozenset()


@dataclass(frozen=True)
class ModelUse:
    """A reference model applied to one stage: which, with what options and name mapping."""

    name: str
    line: int
    options: dict[str, Any] = field(default_factory=dict)
    # model quantity -> a spec/shader name, an expression over them (normalize(Normal)) or a constant
    mapping: dict[str, str | np.ndarray] = field(default_factory=dict)
    # model output -> shader output it is compared with (defaults: the model's targets)
    outputs: dict[str, str] = field(default_factory=dict)
    map_lines: dict[str, int] = field(default_factory=dict)  # model quantity -> line of its map entry


@dataclass(frozen=True)
class Tolerance:
    atol: float | None  # None: derived from float32 and the shininess
    rtol: float | None


@dataclass(frozen=True)
class Case:
    """One explicit case: values for inputs (and uniform overrides) and optional expected outputs."""

    name: str
    line: int
    values: dict[str, Value]
    expected: dict[str, np.ndarray]
    expected_lines: dict[str, int]


@dataclass(frozen=True)
class Mesh:
    """What a program spec draws: a named shape or explicit triangles (object space)."""

    kind: str  # "sphere", "torus", "height_field", "triangles"
    params: dict[str, Any]
    flat: bool  # unshared vertices carrying the facet normal (flat shading)
    line: int


@dataclass(frozen=True)
class PropertySettings:
    """A spec's ``properties:`` section (parsed by shaderlab.spec.properties)."""

    line: int
    checks: tuple[str, ...]  # property names, in the spec's order
    check_lines: dict[str, int]
    examples: int  # Hypothesis examples per property
    batch: int  # most cases per example (one GPU call each)
    specular_gate: bool | None = None  # for light_behind without a model; None: the model's option
    names: dict[str, str] = field(default_factory=dict)  # role -> the spec's name (normal: varyingNormal)


DEFAULT_SIZE = (64, 64)
DEFAULT_PROBES = 256


@dataclass(frozen=True)
class Spec:
    path: Path
    name: str
    description: str
    shaders: dict[Stage, Path]
    shader_lines: dict[Stage, int]
    models: dict[Stage, ModelUse]  # the reference model of each stage
    uniforms: dict[str, Value]  # GL names: "light.ambient", "lights[1].position"
    inputs: dict[str, Value]
    cases: tuple[Case, ...]
    samples: int
    seed: int
    tolerances: dict[str, Tolerance]  # output name -> tolerance; "*" applies to all
    ignore: frozenset[str]  # shader outputs not compared
    textures: dict[str, np.ndarray]
    line_of: dict[str, int]  # top-level key -> line
    mesh: Mesh | None = None  # program specs only
    attributes: dict[str, str] = field(default_factory=dict)  # shader attribute -> mesh array
    size: tuple[int, int] = DEFAULT_SIZE
    probes: int = DEFAULT_PROBES
    properties: PropertySettings | None = None
    # varying -> "smooth" | "flat" | "noperspective": how the reference carries it to the pixels
    # of a program spec, over the vertex model's own choice (never the shader's qualifier)
    interpolation: dict[str, str] = field(default_factory=dict)
    compare: dict[str, str] = field(default_factory=dict)  # output -> kind (direction, position, color)

    @property
    def is_program(self) -> bool:
        return len(self.shaders) == 2

    @property
    def model(self) -> ModelUse | None:
        """The model of a single-stage spec."""
        return next(iter(self.models.values()), None) if not self.is_program else None

    @property
    def stage(self) -> Stage:
        """The stage a single-stage spec runs (vertex takes precedence only when alone)."""
        if len(self.shaders) != 1:
            raise ValueError("program spec has two stages")
        return next(iter(self.shaders))

    def tolerance_for(self, output: str) -> Tolerance:
        return self.tolerances.get(output) or self.tolerances.get("*") or Tolerance(None, None)
