// GLSL 1.10 §3.3 Preprocessor: nested #ifdef, #ifndef, #elif and #else groups, and integer arithmetic in #if.
// Expected: pass.
#version 110
#define LEVEL 2
#ifndef MISSING
#  if LEVEL * 2 == 4 && (LEVEL << 1) == 4
#    ifdef LEVEL
#define GAIN 1.0
#    endif
#  elif LEVEL > 3
broken
#  else
broken
#  endif
#endif
void main() {
    gl_Position = vec4(GAIN);
}
