# The documentation site: scripts/docs.sh builds it (mkdocs build --strict) into site/.
site_name: bearing_mj
site_description: High-speed cylindrical roller bearings with V-shaped pocket cages in MuJoCo, coupled with a thermal network
docs_dir: docs
site_dir: site
strict: true
use_directory_urls: false        # the built pages open from the file system as well

theme:
  name: material
  font: false                    # no web fonts: the site reads offline
  features:
    - navigation.sections
    - navigation.indexes
    - content.code.copy

exclude_docs: |
  validation/templates/

validation:
  omitted_files: info
  absolute_links: info
  unrecognized_links: warn
  anchors: warn

markdown_extensions:
  - toc:
      permalink: true
  - tables
  - admonition
  - pymdownx.superfences
  - pymdownx.snippets:
      base_path: ["."]
      check_paths: true

plugins:
  - search
  - mkdocstrings:
      default_handler: python
      handlers:
        python:
          paths: [src]
          options:
            docstring_style: numpy
            show_source: false
            show_root_heading: true
            show_root_full_path: true
            heading_level: 2
            members_order: source
            filters: ["!^_"]
            merge_init_into_class: true
            separate_signature: true
            show_signature_annotations: true

nav:
  - Home: index.md
  - Tutorials:
      - tutorials/index.md
      - The paper's point: tutorials/paper_point.md
      - Your own bearing: tutorials/own_bearing.md
      - A sweep: tutorials/sweep.md
      - A recording: tutorials/recording.md
      - Results with pandas: tutorials/pandas.md
  - Model reference:
      - reference/index.md
      - Parameters: reference/parameters.md
      - Geometry: reference/geometry.md
      - MJCF model: reference/mjcf.md
      - Contact laws: reference/contact_laws.md
      - Traction: reference/traction.md
      - Starvation: reference/starvation.md
      - Lubricant: reference/lubricant.md
      - Cage land: reference/cage_land.md
      - Drag: reference/drag.md
      - Pocket walls: reference/pocket_walls.md
      - Roller slices: reference/roller_slices.md
      - Roller ends: reference/roller_ends.md
      - Step kernel: reference/kernel.md
      - Kernel arrays: reference/kernel_layout.md
      - Quasi-static analyses: reference/quasistatic.md
      - Settling: reference/settling.md
      - Thermal network: reference/thermal_network.md
      - Deformation: reference/deformation.md
      - Coupling: reference/coupling.md
      - Sweeps: reference/sweeps.md
      - Results: reference/results.md
      - Recording: reference/recording.md
      - Sources: reference/sources.md
      - By section number: MODEL.md
  - Validation:
      - validation/index.md
      - The paper's points: validation/paper_comparison.md
      - The paper's reading: validation/paper_as_printed.md
      - Light-load slip and losses: validation/light_load.md
      - V against straight pockets: validation/pocket_shape.md
      - Sensitivity at 100 N: validation/sensitivity_100N.md
      - Sensitivity at 900 N: validation/sensitivity_900N.md
      - Uncertainty: validation/uncertainty.md
      - Time-step convergence: validation/timestep_convergence.md
      - Slices per roller: validation/slice_convergence.md
      - Roller skew, spatial: validation/spatial_skew.md
      - Spatial convergence: validation/spatial_convergence.md
  - Performance: performance.md
  - Developer guide: developer.md
  - Changelog: changelog.md
  - API reference:
      - api/index.md
      - bearing_mj.params: api/params.md
      - bearing_mj.geometry: api/geometry.md
      - bearing_mj.mjcf: api/mjcf.md
      - bearing_mj.contact: api/contact.md
      - bearing_mj.quasistatic: api/quasistatic.md
      - bearing_mj.dynamics: api/dynamics.md
      - bearing_mj.thermal: api/thermal.md
      - bearing_mj.coupling: api/coupling.md
      - bearing_mj.sweep: api/sweep.md
      - bearing_mj.report: api/report.md
      - bearing_mj.recording: api/recording.md
      - bearing_mj.cli: api/cli.md
