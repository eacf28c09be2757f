"""The spatial model's pieces, built ahead of its step kernel (docs/reference/roller_slices.md).

The spatial MJCF model (``mjcf.build_model(p, motion="spatial")``: free cage and
rollers, the inner ring free to move radially and axially and to tilt) is generated and
exported; its step kernel is not built yet, and no simulation runs it. What is here is
tested against the planar kernel and waits for it.

Modules
-------
bodies         free bodies and the tilting inner ring between MuJoCo's qpos/qvel/qfrc
               and world-frame vectors
pocket_slices  a roller's slices against one wall of its pocket in a free cage: gaps,
               normals, edge weights
race_slices    a roller's race contacts in slices from the bodies' spatial state: gaps,
               rates, surface speeds, and the sliced law's wrenches on roller and ring
"""
