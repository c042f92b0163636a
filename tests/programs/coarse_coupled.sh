# Sourced by the program tests that run the coupled solver on the short
# dimpled prm: the coarse mesh and fixed step that make a period take
# seconds (8 shell elements, 16 interface faces, R_inf = 10, T/40, which is
# beyond the breathing-mode limit of BDF3 at 0.5 MHz: the step is kept).
coarse_coupled_settings() {
  printf 'subsection Shell\n  set Number of elements = 8\nend\n'
  printf 'subsection Mesh\n  set Outer radius = 10\n  set Interface faces = 16\n  set First cell thickness = 0.05\n  set Growth ratio = 1.3\nend\n'
  printf 'subsection Time stepping\n  set Adaptive = false\n  set Initial step = 0.15707963267948966\n  set Maximum step = 0.15707963267948966\n  set Breathing mode limit = false\nend\n'
}
