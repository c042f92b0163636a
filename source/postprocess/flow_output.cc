#include <deal.II/base/mpi.h>
#include <deal.II/base/utilities.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/numerics/data_out.h>

#include <mbshell/core/exceptions.h>
#include <mbshell/core/output_manifest.h>
#include <mbshell/postprocess/flow_output.h>

#include <filesystem>
#include <fstream>
#include <functional>

namespace mbshell
{
  namespace postprocess
  {
    using namespace dealii;

    namespace
    {
      /**
       * The fluid solution on a DoFHandler of the same element with deal.II's
       * default numbering (contiguous per rank), in a full-length serial
       * vector holding this rank's cells' values: all DataOut reads. The
       * flow's own numbering is component-wise (velocity block first), and
       * DataOut's conversion of a vector on it to a distributed vector
       * deadlocked in deal.II 9.4's index-owner consensus under mpirun -np 2
       * (doc/failure-modes.md, "MPI"); a vector on the default numbering
       * converts fine.
       */
      dealii::Vector<double>
      on_default_numbering(const DoFHandler<2>                 &dofs,
                           const TrilinosWrappers::MPI::Vector &v,
                           const DoFHandler<2>                 &plain)
      {
        dealii::Vector<double> values(plain.n_dofs());
        dealii::Vector<double> local(dofs.get_fe().n_dofs_per_cell());
        auto                   plain_cell = plain.begin_active();
        for (const auto &cell : dofs.active_cell_iterators())
          {
            if (cell->is_locally_owned())
              {
                cell->get_dof_values(v, local);
                plain_cell->set_dof_values(local, values);
              }
            ++plain_cell;
          }
        return values;
      }

      /// Whether a VTK XML file was written to its end.
      bool
      ends_with_vtk_file_tag(const std::string &filename)
      {
        std::ifstream        in(filename, std::ios::binary | std::ios::ate);
        const std::streamoff size = in ? std::streamoff(in.tellg()) : 0;
        if (size < 16)
          return false;
        std::string tail(16, ' ');
        in.seekg(size - 16);
        in.read(&tail[0], 16);
        return in && tail.find("</VTKFile>") != std::string::npos;
      }
    } // namespace

    namespace
    {
      /// The fields of write_flow_fields on their patches, handed to write
      /// (the DoFHandler of the default numbering lives as long as it).
      void
      with_flow_patches(const flow::AxisymmetricNavierStokes    &ns,
                        const flow::MeshMotion                  &mesh,
                        const TrilinosWrappers::MPI::Vector     &solution,
                        const std::function<void(DataOut<2> &)> &write)
      {
        using DCI = DataComponentInterpretation::DataComponentInterpretation;
        DoFHandler<2> plain(ns.dof_handler().get_triangulation());
        plain.distribute_dofs(ns.dof_handler().get_fe());
        const dealii::Vector<double> fluid =
          on_default_numbering(ns.dof_handler(), solution, plain);
        DataOut<2> out;
        out.attach_triangulation(ns.dof_handler().get_triangulation());
        out.add_data_vector(
          plain,
          fluid,
          std::vector<std::string>{"velocity",
                                   "velocity",
                                   "pressure_disturbance"},
          std::vector<DCI>{
            DataComponentInterpretation::component_is_part_of_vector,
            DataComponentInterpretation::component_is_part_of_vector,
            DataComponentInterpretation::component_is_scalar});
        out.add_data_vector(
          mesh.dof_handler(),
          mesh.displacement(),
          std::vector<std::string>{"mesh_displacement", "mesh_displacement"},
          std::vector<DCI>(
            2, DataComponentInterpretation::component_is_part_of_vector));
        out.build_patches(mesh.mapping(), 2, DataOut<2>::curved_inner_cells);
        // zlib's best compression took a tenth of a run that writes the
        // fields twenty times a period; its fastest level makes the files
        // about 5 % larger.
        DataOutBase::VtkFlags flags;
        flags.compression_level = DataOutBase::VtkFlags::best_speed;
        out.set_flags(flags);
        write(out);
      }
    } // namespace

    namespace
    {
      /// The patches as directory/flow_NNNNN.pvtu with one .vtu per rank,
      /// each checked to its end tag; the record's name.
      std::string
      write_vtu(const DataOut<2>                     &out,
                const flow::AxisymmetricNavierStokes &ns,
                const std::string                    &directory,
                const unsigned int                    counter)
      {
        const MPI_Comm comm =
          ns.dof_handler().get_triangulation().get_communicator();
        const std::string counter_text = Utilities::int_to_string(counter, 5);
        const std::string piece =
          directory + "/flow_" + counter_text + "." +
          Utilities::int_to_string(Utilities::MPI::this_mpi_process(comm)) +
          ".vtu";
        output_manifest::recorded(piece);
        if (Utilities::MPI::this_mpi_process(comm) == 0)
          output_manifest::recorded(directory + "/flow_" + counter_text +
                                    ".pvtu");
        std::string record;
        bool        complete = true;
        try
          {
            record = out.write_vtu_with_pvtu_record(
              directory + "/", "flow", counter, comm, 5);
          }
        catch (const ExceptionBase &)
          {
            complete = false; // deal.II's ExcIO or ExcFileNotOpen
          }
        // deal.II does not always check its streams: a full disk can leave a
        // truncated file. Each rank checks its own piece, rank 0 the record.
        complete = complete && ends_with_vtk_file_tag(piece);
        if (complete && Utilities::MPI::this_mpi_process(comm) == 0)
          complete = ends_with_vtk_file_tag(directory + "/" + record);
        if (Utilities::MPI::min(complete ? 1 : 0, comm) == 0)
          throw WriteFailure("cannot write the flow fields " + directory +
                             "/flow_" + Utilities::int_to_string(counter, 5) +
                             ".* (is the disk full?)");
        return record;
      }
    } // namespace

    std::string
    write_flow_fields(const flow::AxisymmetricNavierStokes &ns,
                      const flow::MeshMotion               &mesh,
                      const TrilinosWrappers::MPI::Vector  &solution,
                      const std::string                    &directory,
                      const unsigned int                    counter)
    {
      std::string record;
      with_flow_patches(ns, mesh, solution, [&](DataOut<2> &out) {
        record = write_vtu(out, ns, directory, counter);
      });
      return record;
    }

    void
    write_flow_fields_hdf5(const flow::AxisymmetricNavierStokes &ns,
                           const flow::MeshMotion               &mesh,
                           const TrilinosWrappers::MPI::Vector  &solution,
                           const std::string                    &directory,
                           const unsigned int                    counter,
                           const double                          time,
                           std::vector<XDMFEntry>               &entries)
    {
      const MPI_Comm comm =
        ns.dof_handler().get_triangulation().get_communicator();
      const bool        root = Utilities::MPI::this_mpi_process(comm) == 0;
      const std::string name =
        "flow_" + Utilities::int_to_string(counter, 5) + ".h5";
      const std::string file = directory + "/" + name;
      const std::string xdmf = directory + "/flow.xdmf";
      if (root)
        {
          output_manifest::recorded(file);
          output_manifest::recorded(xdmf);
        }
      with_flow_patches(ns, mesh, solution, [&](DataOut<2> &out) {
        // Vertices shared by cells once, each field at them.
        DataOutBase::DataOutFilter filter(
          DataOutBase::DataOutFilterFlags(true, true));
        out.write_filtered_data(filter);
        out.write_hdf5_parallel(filter, file, comm);
        entries.push_back(out.create_xdmf_entry(filter, name, time, comm));
        // The XDMF text needs the patches' cell type: the same DataOut.
        out.write_xdmf_file(entries, xdmf, comm);
      });
      if (Utilities::MPI::min(std::filesystem::exists(file) &&
                                  std::filesystem::file_size(xdmf) > 0 ?
                                1 :
                                0,
                              comm) == 0)
        throw WriteFailure("cannot write the flow fields " + file +
                           " and flow.xdmf (is the disk full?)");
    }
  } // namespace postprocess
} // namespace mbshell
