<?xml version="1.0" encoding="utf-8"?>
<!-- The suite's "low sun" (written for Nusselt from a description): the Sun's 0.53-degree
     disk 2 degrees above the horizon over a gently bumpy terrain (terrain.obj, from
     make_terrain.py; faces tilted by a few degrees), so that the sun's cap crosses the local
     horizon on many faces and grazes the rest; the terrain shadows itself. Direct lighting
     with MIS. -D sun_elevation is not a parameter: the direction below is for 2 degrees. -->
<scene version="3.0.0">
  <default name="spp" value="16"/>
  <default name="width" value="256"/>
  <default name="height" value="160"/>
  <default name="bsdf_samples" value="1"/>
  <default name="sun_angle" value="0.53"/>

  <integrator type="direct">
    <integer name="emitter_samples" value="1"/>
    <integer name="bsdf_samples" value="$bsdf_samples"/>
  </integrator>

  <sensor type="perspective">
    <float name="fov" value="50"/>
    <transform name="to_world">
      <lookat origin="0, 1.6, 6.5" target="0, 0, -1" up="0, 1, 0"/>
    </transform>
    <sampler type="independent">
      <integer name="sample_count" value="$spp"/>
    </sampler>
    <film type="hdrfilm">
      <integer name="width" value="$width"/>
      <integer name="height" value="$height"/>
      <rfilter type="box"/>
    </film>
  </sensor>

  <shape type="obj">
    <string name="filename" value="terrain.obj"/>
    <bsdf type="diffuse">
      <rgb name="reflectance" value="0.55, 0.5, 0.42"/>
    </bsdf>
  </shape>

  <!-- a glossy boulder catching the grazing light -->
  <shape type="sphere">
    <point name="center" x="0.8" y="0.15" z="1.0"/>
    <float name="radius" value="0.3"/>
    <bsdf type="roughplastic">
      <string name="distribution" value="ggx"/>
      <float name="alpha" value="0.2"/>
      <rgb name="diffuse_reflectance" value="0.3, 0.3, 0.32"/>
    </bsdf>
  </shape>

  <!-- the sun, 2 degrees above the horizon, from the left -->
  <emitter type="directional">
    <vector name="direction" x="0.9593" y="-0.0349" z="0.2798"/>
    <rgb name="irradiance" value="60, 52, 40"/>
    <float name="angle" value="$sun_angle"/>
  </emitter>
</scene>
