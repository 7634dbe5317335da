<?xml version="1.0" encoding="UTF-8"?>
<!-- A city model in a scene: the generated CityJSON block of examples/small-city (terraced
     houses with gabled roofs wall to wall, a courtyard block, a tower on a podium), in its map
     coordinates (SWEREF99 TM, EPSG:3006). urbanray moves it to a local origin, cuts the
     walls the houses share, and - with no <location> here - takes the site from the model's
     coordinates (about 57.7 N 11.97 E). One summer day under the synthetic clear sky.
     Regenerate the model with: python3 examples/small-city/make_city.py -->
<scene version="1" name="small-city">
  <settings patch_size_m="2.0" seed="1"/>
  <time start="2003-07-30T00:00" end="2003-07-30T23:00" step_min="60"/>
  <weather clear_sky="true"/>
  <buildings>
    <city file="small-city.city.json" material="red_brick" roof_material="tar_paper"/>
  </buildings>
  <sensors>
    <!-- In the street in front of the terraced houses, 1.5 m up (EPSG:3006 metres). -->
    <sensor name="street" x_m="319014" y_m="6398994" z_m="1.5" type="six_directional"/>
  </sensors>
</scene>
