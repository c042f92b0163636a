#ifndef mbshell_tests_flow_flow_tests_h
#define mbshell_tests_flow_flow_tests_h

// Shared set-up of the flow tests.

#include <mbshell/flow/exterior_mesh.h>
#include <mbshell/time/bdf.h>

inline mbshell::flow::ExteriorMeshParameters
polar_mesh(const double       outer_radius,
           const double       first_cell,
           const double       growth,
           const unsigned int interface_faces,
           const unsigned int refinements)
{
  mbshell::flow::ExteriorMeshParameters m;
  m.outer_radius    = outer_radius;
  m.first_cell      = first_cell;
  m.growth          = growth;
  m.interface_faces = interface_faces;
  m.refinements     = refinements;
  return m;
}

inline mbshell::time::StepControl
fixed_steps(const double dt)
{
  mbshell::time::StepControl sc;
  sc.adaptive = false;
  sc.initial = sc.maximum = dt;
  sc.minimum              = 1e-3 * dt;
  return sc;
}

#endif
