"""Which globals a shader's code refers to (static use), from glslang's typed AST (``-i``).

glslang prints each reference to a variable as a symbol node, ``0:LINE  'name' ( type)``, in the
function bodies and the global initializers above the "Linker Objects" list; the names found
there are the statically used ones. Only the names are read: the declarations themselves, types
and sizes included, are shaderlab.glsl.scan's, from the source.
"""
from __future__ import annotations

import re

_SYMBOL = re.compile(r"^0:\d+\s+'(?P<name>[^']+)'\s+\(", re.MULTILINE)
_LINKER_OBJECTS = re.compile(r"^\S*\s*Linker Objects\s*$", re.MULTILINE)


def static_use(ast_text: str) -> frozenset[str]:
    """The names of the symbols the code of ``ast_text`` refers to (locals and parameters
    included: a caller intersects them with its globals)."""
    end = _LINKER_OBJECTS.search(ast_text)
    code = ast_text if end is None else ast_text[:end.start()]
    return frozenset(match["name"] for match in _SYMBOL.finditer(code))
