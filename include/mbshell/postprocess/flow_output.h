#ifndef mbshell_postprocess_flow_output_h
#define mbshell_postprocess_flow_output_h

#include <deal.II/lac/trilinos_vector.h>

#include <mbshell/flow/mesh_motion.h>
#include <mbshell/flow/navier_stokes.h>

#include <string>

namespace mbshell
{
  namespace postprocess
  {
    /**
     * Velocity, pressure disturbance p - P_inf(t) (the coupled bubble's
     * pressure unknown, FlowStepData::pressure_gauge) and mesh displacement
     * on the deformed domain (the Eulerian Q2 mapping, two subdivisions per
     * cell), dimensionless (units R0, R0 omega, rho R0^2 omega^2), as
     * directory/flow_NNNNN.pvtu with one .vtu per rank. Returns the pvtu
     * file name (relative to the directory) for a PVD record.
     */
    std::string
    write_flow_fields(const flow::AxisymmetricNavierStokes        &ns,
                      const flow::MeshMotion                      &mesh,
                      const dealii::TrilinosWrappers::MPI::Vector &solution,
                      const std::string                           &directory,
                      const unsigned int                           counter);
  } // namespace postprocess
} // namespace mbshell

#endif
