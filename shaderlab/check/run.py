"""Check one spec: compile, bind, run on the GPU (in a child process), compare with the reference."""
from __future__ import annotations

import threading
import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import TYPE_CHECKING, Any, TypeVar

import numpy as np

from shaderlab.check.rerun import (
    ORDER_DEPENDENT,
    nondeterministic,
    reversed_cases,
    same_outputs,
)
from shaderlab.compare.expect import Expectations, expectations, model_quantities
from shaderlab.compile import Compiled, CompileFailed, Compiler, declare, find_compiler
from shaderlab.compile.check_cache import compile_cached
from shaderlab.compile.project import gl_source, project_options
from shaderlab.diagnostics import Diagnostic, Severity
from shaderlab.errors import ShaderlabError, SpecError, UsageError
from shaderlab.execute.bind import bind_stage, require_inputs
from shaderlab.execute.job import ExecuteJob, ExecuteOutcome, RunFailure, execute_job
from shaderlab.execute.passthrough import fragment_inputs
from shaderlab.glsl.declarations import Declarations
from shaderlab.glsl.source import read_source
from shaderlab.glsl.stages import Stage
from shaderlab.glsl.types import Reflection, Variable
from shaderlab.sandbox.worker import Workers
from shaderlab.spec import Spec, load_spec
from shaderlab.spec.cases import CaseTable, build_cases, uniform_values

if TYPE_CHECKING:
    from shaderlab.compare.results import PropertyResult, SpecResult
    from shaderlab.compile.cache import Store

# The comparison and its records (shaderlab.compare.verdict, .results) are imported where a result
# is made: after the GPU job is handed over, while the worker shades, or on a failure's path.

DEFAULT_TIMEOUT_S = 10.0


@dataclass(frozen=True)
class CheckOptions:
    samples: int | None = None  # None: the spec's own
    seed: int | None = None
    timeout: float = DEFAULT_TIMEOUT_S
    memory_limit: int | None = None  # bytes; None: shaderlab.sandbox.job's default
    isolate: bool = True  # False runs in-process (tests, benchmarks)
    examples: int | None = None  # Hypothesis examples per property; None: the spec's; 0: no properties
    profile: str | None = None  # Hypothesis profile (shaderlab.properties.profiles); None: the default
    # Warm GPU workers (shaderlab.check.workers) that run the GPU jobs; None: a child per job.
    workers: Workers | None = field(default=None, compare=False)
    # The persistent store of compiles (shaderlab.compile.check_cache); None: compile every run.
    cache: Store | None = field(default=None, compare=False)
    # Shrink only the property failure a one-case report shows (grading's feedback): none when a
    # named case fails, else the first failing property's. The cases are compared first, then
    # the properties run (a GPU job of their own when isolated). Verdicts are the same either way.
    shrink_shown: bool = False


def with_overrides(spec: Spec, overrides: Mapping[Stage, Path]) -> Spec:
    """Swap in other files for the stages the spec has (a spec without that stage is unchanged)."""
    swapped = {stage: path.resolve() for stage, path in overrides.items() if stage in spec.shaders}
    for stage, path in swapped.items():
        if not path.is_file():
            raise UsageError(f"--shader {stage.value}={path}: file not found")
    return replace(spec, shaders={**spec.shaders, **swapped})


def check_spec(spec_path: Path, overrides: Mapping[Stage, Path] | None = None,
               options: CheckOptions = CheckOptions(), compiler: Compiler | None = None) -> SpecResult:
    """Check one spec. A bad spec raises SpecError; a failing shader is a FAILED result."""
    started = time.perf_counter()
    spec = with_overrides(load_spec(spec_path, options.cache), overrides or {})
    result = _check(spec, options, compiler or find_compiler())
    return replace(result, seconds=time.perf_counter() - started)


def _check(spec: Spec, options: CheckOptions, compiler: Compiler) -> SpecResult:
    for stage, path in spec.shaders.items():
        if not path.exists():
            raise SpecError(f"shader file not found: {path}", path=str(spec.path),
                            line=spec.shader_lines.get(stage), hint="paths are relative to the spec")
        read_source(path)  # a binary, a device or a FIFO: its own one-line error, before glslang
    if spec.is_program:
        return _check_linked_program(spec, options, compiler)
    stage, path = next(iter(spec.shaders.items()))
    compile_options = project_options(spec.path, [path])
    once = compile_cached(options.cache, compiler, [(stage, path)], compile_options)
    compiled = list(once.diagnostics[path])
    active = _reflection(spec, once, "compile error")
    if not isinstance(active, Reflection):
        return active
    declared = declare(compiler, stage, path, compile_options)  # the AST compile_for_check made
    table = build_cases(spec, options.samples, options.seed)
    # glslang reflects no inputs for a lone fragment shader: static use from its AST says which count.
    used_inputs = declared.used_inputs()
    require_inputs(spec, path.name, declared, used_inputs, table)
    # The spec's mistakes surface here, before the GPU work starts; the reference's evaluation
    # then runs while the child shades (see _overlapped).
    prepared = model_quantities(spec, spec.model, table) if spec.model is not None else ({}, ())
    model_inputs = prepared[1]
    binding = bind_stage(spec, stage, path.name, declared, active.uniforms, used_inputs, table,
                         model_inputs)
    text = gl_source(path, compile_options)
    feed = fragment_inputs(text, binding.inputs, binding.input_vars) if stage is Stage.FRAGMENT else None
    job = ExecuteJob(str(path), text, binding, table.count, feed)

    def expect() -> Expectations:
        return expectations(spec, spec.model, table, prepared=prepared)

    properties: tuple[PropertyResult, ...] = ()
    later = spec.properties is not None and options.examples != 0 and options.shrink_shown
    if spec.properties is None or options.examples == 0 or later:
        outcome, expected = _overlapped(lambda: _start(execute_job, job, options), expect, options)
    else:
        both, expected = _overlapped(
            lambda: _start_with_properties(spec, job, options, declared, active.uniforms,
                                           used_inputs, model_inputs), expect, options)
        outcome, properties = both
    from shaderlab.compare.results import FAILED
    from shaderlab.compare.verdict import spec_result

    failed = dict(cases=table.count, failed_cases=table.count, diagnostics=(*compiled, *binding.diagnostics))
    if isinstance(outcome, RunFailure):
        return spec_result(spec, status=FAILED, reason=outcome.reason, message=outcome.message, **failed)
    diagnostics = (*compiled, *binding.diagnostics, *_run_notes(spec, outcome, active.uniforms))
    unwritten = [name for name in declared.outputs if name not in declared.used]
    result = _compare(spec, table, expected, outcome, binding.output_vars, diagnostics, unwritten)
    if result.reason in ("wrong output", "non-finite output") and not ORDER_DEPENDENT.search(job.text):
        again = _start(execute_job, reversed_cases(job), options)()
        if not isinstance(again, RunFailure):
            again = replace(again, outputs={k: v[::-1] for k, v in again.outputs.items()})
        if not isinstance(again, RunFailure) and not same_outputs(outcome, again):
            return nondeterministic(result, outcome, again)
    if later:
        named_fails = any(f.line is not None for f in result.failures)
        ran = _properties_after(spec, job, options, declared, active.uniforms, used_inputs, model_inputs,
                                named_fails)
        if isinstance(ran, RunFailure):
            return spec_result(spec, status=FAILED, reason=ran.reason, message=ran.message, **failed)
        properties = ran
    return with_properties(result, properties)


T = TypeVar("T")
U = TypeVar("U")
J = TypeVar("J")


def _overlapped(start_gpu: Callable[[], Callable[[], T]], reference: Callable[[], U],
                options: CheckOptions) -> tuple[T, U]:
    """The GPU child and the NumPy reference at once: on two cores the reference's evaluation
    hides behind the child's shading. The child is forked here, before the thread exists (a fork
    copies no other thread, nor the locks it may hold); the thread only waits on the child's
    pipe. In-process runs (no child) stay on this thread, which owns the GL context."""
    if not options.isolate:
        return start_gpu()(), reference()
    wait = start_gpu()
    outcome: list[tuple[bool, Any]] = []

    def waiting() -> None:
        try:
            outcome.append((True, wait()))
        except BaseException as error:  # noqa: BLE001 - raised again on this thread
            outcome.append((False, error))

    # A daemon thread (not concurrent.futures: its import costs a one-spec check ~5 ms): on
    # Ctrl-C this thread does not wait for the child's outcome; the child dies with this
    # process (the sandbox's death signal), and the interrupt ends the run now.
    thread = threading.Thread(target=waiting, name="shaderlab-gpu-wait", daemon=True)
    thread.start()
    expected = reference()
    import shaderlab.compare.verdict  # noqa: F401 - loaded while the GPU shades: the result needs it next
    thread.join()
    done, value = outcome[0]
    if not done:
        raise value
    result: T = value
    return result, expected


def _start_with_properties(spec: Spec, job: ExecuteJob, options: CheckOptions, declared: Declarations,
                           active: Mapping[str, Variable], used: Sequence[str], helpers: Sequence[str],
                           ) -> Callable[[], tuple[ExecuteOutcome | RunFailure, tuple[PropertyResult, ...]]]:
    """The cases, then the properties, in one child: Hypothesis drives the GPU from there."""
    from shaderlab.properties.profiles import RunSettings, default_profile
    from shaderlab.properties.runner import (
        CasesAndProperties,
        PropertyJob,
        run_cases_and_properties,
    )

    run = RunSettings(options.profile or default_profile(), options.seed, options.examples)
    property_job = PropertyJob(spec, job, declared, tuple(active), tuple(used), tuple(helpers), run)
    assert spec.properties is not None
    # --timeout bounds the whole child, properties included: it is CPU time, so a loaded machine
    # does not use it up, and a runaway costs the spec T seconds, not T per property.
    wait = _start(run_cases_and_properties, CasesAndProperties(job, property_job), options)

    def result() -> tuple[ExecuteOutcome | RunFailure, tuple[PropertyResult, ...]]:
        both = wait()
        return (both, ()) if isinstance(both, RunFailure) else both
    return result


def _properties_after(spec: Spec, job: ExecuteJob, options: CheckOptions, declared: Declarations,
                      active: Mapping[str, Variable], used: Sequence[str], helpers: Sequence[str],
                      named_fails: bool) -> tuple[PropertyResult, ...] | RunFailure:
    """options.shrink_shown: the properties once the cases are compared, shrinking only the
    failure a one-case report shows (a failing named case is shown before any property's)."""
    from shaderlab.properties.profiles import (
        SHRINK_FIRST,
        SHRINK_NONE,
        RunSettings,
        default_profile,
    )
    from shaderlab.properties.runner import PropertyJob, run_properties

    run = RunSettings(options.profile or default_profile(), options.seed, options.examples,
                      SHRINK_NONE if named_fails else SHRINK_FIRST)
    ran: tuple[PropertyResult, ...] | RunFailure = _execute(
        run_properties, PropertyJob(spec, job, declared, tuple(active), tuple(used), tuple(helpers), run), options)
    return ran


def with_properties(result: SpecResult, properties: tuple[PropertyResult, ...]) -> SpecResult:
    """A failed property fails the spec; the cases' own verdict and reason come first."""
    from shaderlab.compare.results import FAILED

    result = replace(result, properties=properties)
    failed = [p for p in properties if not p.passed]
    if not failed or not result.passed:
        return result
    first = failed[0]
    names = ", ".join(f"'{p.name}'" for p in failed)
    because = first.message
    if first.failure is not None:
        case = first.failure.case
        wanted = f"expected {case.expected}" if case.expected else "expected a finite number"
        because = case.explanation or f"{case.output} = {case.actual}, {wanted}"
    return replace(result, status=FAILED, reason="property failed",
                   message=f"propert{'ies' if len(failed) > 1 else 'y'} {names} fail{'' if len(failed) > 1 else 's'}: {because}")


def _check_linked_program(spec: Spec, options: CheckOptions, compiler: Compiler) -> SpecResult:
    from shaderlab.check.program_check import check_program

    files = [(Stage.VERTEX, spec.shaders[Stage.VERTEX]), (Stage.FRAGMENT, spec.shaders[Stage.FRAGMENT])]
    compile_options = project_options(spec.path, [path for _, path in files])
    once = compile_cached(options.cache, compiler, files, compile_options)
    compiled = [d for diagnostics in once.diagnostics.values() for d in diagnostics]
    linked = _reflection(spec, once, "link error")
    if not isinstance(linked, Reflection):
        return linked
    result = check_program(spec, compiler, lambda func, job: _execute(func, job, options),
                           compile_options)
    return replace(result, diagnostics=(*compiled, *result.diagnostics))


def _reflection(spec: Spec, compiled: Compiled, link_reason: str) -> Reflection | SpecResult:
    """The program's reflection, or the spec's FAILED result: a file's compile error first, then
    what linking reports (``link_reason``)."""
    failure = _compile_failure(spec, [d for found in compiled.diagnostics.values() for d in found])
    if failure is not None:
        return failure
    reflection = compiled.reflection
    if isinstance(reflection, CompileFailed):
        from shaderlab.compare.results import FAILED
        from shaderlab.compare.verdict import spec_result

        return spec_result(spec, status=FAILED, reason=link_reason, message=str(reflection),
                           diagnostics=tuple(reflection.diagnostics))
    assert reflection is not None  # None only where a file has a compile error
    return reflection


def _compile_failure(spec: Spec, diagnostics: Sequence[Diagnostic]) -> SpecResult | None:
    errors = [d for d in diagnostics if d.severity is Severity.ERROR]
    if not errors:
        return None
    from shaderlab.compare.results import FAILED
    from shaderlab.compare.verdict import spec_result

    first = errors[0]
    return spec_result(spec, status=FAILED, reason="compile error",
                 message=f"{Path(first.path).name}:{first.line or '?'}: {first.message}",
                 diagnostics=tuple(diagnostics))


def _execute(func: Callable[[J], T], job: J, options: CheckOptions) -> T | RunFailure:
    """Run ``func(job)`` on the GPU: in a child process with limits unless isolation is off.

    What the driver or the executor refuses (a shader Mesa rejects, an input it cannot feed) is
    the shader's failure, reported with its message, not an error of the spec run.
    """
    return _start(func, job, options)()


def _start(func: Callable[[J], T], job: J, options: CheckOptions) -> Callable[[], T | RunFailure]:
    """_execute in two steps: the job starts now (a child of its own, or on a warm worker of
    ``options.workers``), the returned call waits for its outcome."""
    if not options.isolate:
        return lambda: _outcome(lambda: func(job))
    from shaderlab.sandbox.job import start_isolated

    kwargs = {} if options.memory_limit is None else {"memory_limit": options.memory_limit}
    start = start_isolated if options.workers is None else options.workers.submit
    wait = start(func, (job,), timeout=options.timeout, **kwargs)
    return lambda: _outcome(wait)


def _outcome(run: Callable[[], object]) -> Any:  # T | RunFailure
    from shaderlab.sandbox.job import ChildFailure

    try:
        outcome = run()
    except SpecError:
        raise
    except ShaderlabError as error:
        # Imported here, on a failure only: a parent whose GPU work runs on a worker never loads
        # the runners otherwise (a DriverError from the worker has loaded its module already).
        from shaderlab.execute.program import DriverError

        return RunFailure("driver error" if isinstance(error, DriverError) else "execution error", str(error))
    if isinstance(outcome, ChildFailure):
        return RunFailure(outcome.reason, outcome.message)
    return outcome


def _run_notes(spec: Spec, outcome: ExecuteOutcome, active: Mapping[str, Variable]) -> list[Diagnostic]:
    """Uniforms the shader uses that the spec leaves at zero. The driver may call a whole struct
    active when one member is used; glslang's reflection says which members really are."""
    notes = []
    for name in outcome.unset_uniforms:
        if name not in active:
            continue
        notes.append(Diagnostic(str(spec.path), spec.line_of.get("uniforms"), None, "SPEC002",
                                Severity.WARNING,
                                f"uniform '{name}' is used by the shader but the spec does not set it "
                                "(it keeps GL's default of zero)"))
    if outcome.discarded is not None and outcome.discarded.any():
        count = int(outcome.discarded.sum())
        notes.append(Diagnostic(str(spec.path), None, None, "SPEC003", Severity.WARNING,
                                f"the shader discarded the fragment in {count} case(s); "
                                "their outputs read as 0"))
    return notes


def _compare(spec: Spec, table: CaseTable, expected: Expectations, outcome: ExecuteOutcome,
             output_vars: Sequence[Variable], diagnostics: Sequence[Diagnostic],
             unwritten: Sequence[str] = ()) -> SpecResult:
    from shaderlab.compare.verdict import compare_outputs, result_of

    inputs = [n for n in table.values if n in spec.inputs or any(n in c.values for c in spec.cases)]
    base = _base_uniforms(spec)
    comparison = compare_outputs(spec, table, expected, outcome.outputs, [v.name for v in output_vars], inputs,
                                 base, discarded=outcome.discarded, unwritten=unwritten)
    scene = {name: base[name] for name in spec.uniforms if name in base}
    return result_of(spec, [(comparison, table.count)], diagnostics, scene)


def _base_uniforms(spec: Spec) -> dict[str, np.ndarray]:
    """Uniform values before any case overrides them: a failure shows only the overrides."""
    try:
        return uniform_values(spec)
    except SpecError:  # a uniform computed from per-case inputs has no single base value
        return {}


