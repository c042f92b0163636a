"""The ranges of a run's flow fields at every output time, from flow.xdmf
(Output/Flow format = hdf5) or flow.pvd (vtu), as CSV on stdout: time (us),
number of points, pressure disturbance min and max, largest velocity
magnitude. Run it with ParaView's Python:

    pvbatch contrib/flow_ranges.py RUN/flow.xdmf
"""
import sys

from paraview.simple import PVDReader, XDMFReader


def main():
    if len(sys.argv) != 2:
        raise SystemExit(__doc__)
    name = sys.argv[1]
    reader = (XDMFReader(FileNames=[name]) if name.endswith(".xdmf")
              else PVDReader(FileName=name))
    reader.UpdatePipelineInformation()
    print("t_us,points,p_min,p_max,u_max")
    for t in reader.TimestepValues:
        reader.UpdatePipeline(t)
        info = reader.GetDataInformation()
        p = reader.PointData["pressure_disturbance"].GetRange()
        u = reader.PointData["velocity"].GetRange(-1)
        print("%.12g,%d,%.12g,%.12g,%.12g" % (
            t, info.GetNumberOfPoints(), p[0], p[1], u[1]))


if __name__ == "__main__":
    main()
