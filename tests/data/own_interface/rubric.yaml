name: Lights of our own
timeout: 60
parts:
  - name: Vertex-lit part
    spec: gouraud_vertex.yaml
    files: {vertex: gouraud.vert}
    points: 10
    credit: fraction
    solution: {fragment: gouraud.frag}
  - name: Attenuated fragment part
    spec: lit_fragment.yaml
    files: {fragment: lit.frag}
    points: 10
    credit: fraction
    solution: {vertex: lit.vert}
    lint: {SL401: 1}
  - name: Vertex stage and the whole program
    specs: [lit_vertex.yaml, lit_program.yaml]
    files: {vertex: lit.vert, fragment: lit.frag}
    points: 10
    credit: all_or_nothing
    visibility: hidden
