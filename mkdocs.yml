# The documentation site: scripts/docs builds it into build/site (mkdocs from Debian 12).
site_name: creepdem
site_description: DEM simulation of thermally activated creep in granular soils
docs_dir: docs
site_dir: build/site
use_directory_urls: false
strict: true
theme:
  name: mkdocs
  highlightjs: false
markdown_extensions:
  - tables
  - toc:
      permalink: false
nav:
  - Home: index.md
  - User guide: guide.md
  - Key reference: keys.md
  - Physics: physics.md
  - Design conventions: DESIGN.md
  - The engine: engine.md
  - Results: results.md
  - Performance: performance.md
  - Engineering notes: engineering-notes.md
  - Dependencies: dependencies.md
