"""glslang, the Khronos reference compiler: finding it, compiling, linking, the typed AST and
reflection, with its messages as Diagnostics. Two backends give the same results: the wheel's
libglslang in-process (``inprocess`` over ``libglslang``) and glslangValidator processes
(``process``)."""
from __future__ import annotations

from shaderlab.compile.api import (
    ast_texts,
    check_shaders,
    compile_for_check,
    compile_shaders,
    declare,
    glslang_version,
    link_programs,
    reflect,
)
from shaderlab.compile.discovery import (
    BACKEND_VAR,
    ENV_VAR,
    INSTALL_HINT,
    Compiler,
    find_compiler,
)
from shaderlab.compile.memo import Compiled
from shaderlab.compile.messages import (
    GLSLANG_CODES,
    CompileFailed,
    Program,
    parse_output,
)

__all__ = ["BACKEND_VAR", "ENV_VAR", "GLSLANG_CODES", "INSTALL_HINT", "CompileFailed", "Compiled", "Compiler",
           "Program", "ast_texts", "check_shaders", "compile_for_check", "compile_shaders", "declare",
           "find_compiler", "glslang_version", "link_programs", "parse_output", "reflect"]
