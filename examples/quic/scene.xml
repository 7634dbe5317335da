<?xml version="1.0" encoding="UTF-8"?>
<!-- A QUIC project's buildings (QU_buildings.inp beside this file) in an urbanray scene:
     two boxes (one rotated 30 degrees), an L-shaped polygon building and an elliptical
     building read as its bounding box; the canopy (building 4) is skipped with a warning.
     Regenerate an equivalent stand-alone scene with `urbanray import quic QU_buildings.inp`. -->
<scene version="1" name="quic-example">
  <location latitude_deg="40.78" longitude_deg="-111.89" utc_offset_h="-7" elevation_m="1288"/>
  <settings patch_size_m="4" seed="1"/>
  <ground material="asphalt" x0_m="-25" y0_m="-10" x1_m="235" y1_m="165"/>
  <buildings quic="QU_buildings.inp"/>
  <sensors>
    <sensor name="notch" x_m="15" y_m="65" z_m="1.5" type="six_directional"/>
  </sensors>
</scene>
