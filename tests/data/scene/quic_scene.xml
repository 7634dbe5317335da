<?xml version="1.0" encoding="UTF-8"?>
<!-- The QUIC fixture plus one explicit building: both kinds in one scene. -->
<scene version="1" name="quic-fixture">
  <settings patch_size_m="4"/>
  <ground x0_m="-30" y0_m="-10" x1_m="240" y1_m="170"/>
  <buildings quic="QU_buildings.inp">
    <building id="10" x_m="120" y_m="120" length_m="10" width_m="10" height_m="5"
              material="concrete" roof_material="metal_roof"/>
  </buildings>
</scene>
