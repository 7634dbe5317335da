<?xml version="1.0" encoding="UTF-8"?>
<!-- Two buildings on a small asphalt ground in Gothenburg: a 20 m x 10 m x 30 m brick box and
     a 20 m x 15 m x 12 m footprint building, a black test plate and two sensors. About 8,000
     patches of at most 1 m. The format is described in docs/scene-format.md. -->
<scene version="1" name="two-buildings">
  <location latitude_deg="57.70" longitude_deg="11.97" utc_offset_h="1" elevation_m="12"/>
  <settings patch_size_m="1.0" seed="1"/>
  <!-- A summer day in local standard time (UTC+1), under the synthetic clear sky; point
       <weather epw="..."/> at an EPW file (e.g. from climate.onebuilding.org) for real weather. -->
  <time start="2021-07-30T00:00" end="2021-07-30T23:00" step_min="60"/>
  <weather clear_sky="true"/>
  <!-- Reaches 20 m past the buildings to the west, east and north and 25 m to the south. -->
  <ground material="asphalt" x0_m="-20" y0_m="-25" x1_m="70" y1_m="35"/>
  <buildings>
    <building id="1" x_m="0" y_m="0" length_m="20" width_m="10" height_m="30"
              rotation_deg="0" base_height_m="0" material="red_brick" roof_material="tar_paper"/>
    <building id="2" height_m="12"><footprint>30,0 50,0 50,15 30,15</footprint></building>
  </buildings>
  <surfaces>  <!-- free-standing planar polygons, e.g. test geometry -->
    <surface name="plate" material="black"><polygon>10,-15,1 11,-15,1 11,-14,1 10,-14,1</polygon></surface>
  </surfaces>
  <sensors>
    <!-- A weather station 5 m south of building 1; a sensor 1 cm off its south wall. -->
    <sensor name="station" x_m="5" y_m="-5" z_m="1.1" type="six_directional"/>
    <sensor name="wall" x_m="5" y_m="-0.01" z_m="10" normal="0 -1 0"/>
  </sensors>
</scene>
