"""The spatial model's step kernel and its pieces (docs/reference/kernel.md, "The spatial
kernel"; docs/reference/roller_slices.md).

The spatial MJCF model (``mjcf.build_model(p, motion="spatial")``: free cage and
rollers, the inner ring free to move radially and axially and to tilt) runs under
:func:`.step.spatial_forces`, a native control callback like the planar kernel's, with
every roller's races and pocket walls in slices and its end faces against the outer
ring's ribs and the pocket's ends (docs/reference/roller_ends.md).
:class:`.run.SpatialRun` steps it beside a planar :class:`~bearing_mj.dynamics.Simulation`;
the planar simulation's settling, window, results and coupling do not run the spatial
model yet.

The kernel computes in registers (tuples of three floats, ``vectors``);
``race_slices`` and ``pocket_slices`` are the same kinematics written with arrays, slice
by slice, readable against docs/reference/roller_slices.md: the tests check the
kernel's contacts against them.

Modules
-------
bodies           free bodies and the tilting inner ring between MuJoCo's qpos/qvel/qfrc
                 and world-frame vectors
layout           the spatial kernel's parameter block and its slices' state
pocket_slices    a roller's slices against one wall of its pocket in a free cage: gaps,
                 normals, edge weights (arrays; the tests' reference)
race_slices      a roller's race contacts in slices from the bodies' spatial state: gaps,
                 rates, surface speeds, and the sliced law's wrenches on roller and ring
                 (arrays; the tests' reference)
wall_slices      one slice on one pocket wall: speeds, the wall's law, the wrenches
roller_contacts  a roller on a race and on a wall, slice by slice, with their powers
end_contacts     a roller's end face against a plane (a rib, a pocket's end): its
                 quadrature points, the foundation's pressure and the traction
vectors          3-vectors as tuples for the kernel's registers
step             spatial_forces, the kernel: per roller its contacts and drag; the
                 cage's land and windage; the load; the planar accounting
run              SpatialRun: the spatial model beside a planar run, its arrays and start
reference        an independent integration of the spatial model (scipy's DOP853)
"""
