<scene version="1" name="two-buildings">
  <location latitude_deg="57.70" longitude_deg="11.97" utc_offset_h="1" elevation_m="12"/>
  <settings patch_size_m="1.0" seed="1"/>
  <ground material="asphalt" x0_m="-50" y0_m="-50" x1_m="50" y1_m="50"/>
  <buildings>
    <building id="1" x_m="0" y_m="0" length_m="20" width_m="10" height_m="30"
              rotation_deg="0" base_height_m="0" material="red_brick" roof_material="tar_paper"/>
    <building id="2" height_m="12"><footprint>30,0 50,0 50,15 30,15</footprint></building>
  </buildings>
  <surfaces>  <!-- free-standing planar polygons, e.g. test geometry -->
    <surface name="plate" material="black"><polygon>0,0,1 1,0,1 1,1,1 0,1,1</polygon></surface>
  </surfaces>
  <sensors>
    <sensor name="station" x_m="5" y_m="-5" z_m="1.1" type="six_directional"/>
    <sensor name="wall" x_m="5" y_m="-0.01" z_m="10" normal="0 -1 0"/>
  </sensors>
</scene>
