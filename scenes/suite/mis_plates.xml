<?xml version="1.0" encoding="utf-8"?>
<!-- The suite's "MIS plates" (written for Nusselt from the description of Veach's classic
     set-up, not copied): four glossy metal plates from near-mirror to rough, each tilted to
     mirror a row of four sphere lights of very different sizes (equal power: radiance ~ 1/r^2)
     towards the camera; direct lighting with MIS (one emitter and one BSDF sample per shading
     sample, power heuristic). Small lights and sharp lobes: where projected sampling of the
     light is expected to gain least. -->
<scene version="3.0.0">
  <default name="spp" value="16"/>
  <default name="width" value="256"/>
  <default name="height" value="160"/>
  <default name="bsdf_samples" value="1"/>

  <integrator type="direct">
    <integer name="emitter_samples" value="1"/>
    <integer name="bsdf_samples" value="$bsdf_samples"/>
  </integrator>

  <sensor type="perspective">
    <float name="fov" value="34"/>
    <transform name="to_world">
      <lookat origin="0, 2.2, 9" target="0, 1.3, -0.6" up="0, 1, 0"/>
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

  <bsdf type="diffuse" id="room">
    <rgb name="reflectance" value="0.4, 0.4, 0.4"/>
  </bsdf>

  <!-- floor (y = 0) and back wall (z = -5) -->
  <shape type="rectangle">
    <transform name="to_world">
      <scale value="10"/>
      <rotate x="1" angle="-90"/>
    </transform>
    <ref id="room"/>
  </shape>
  <shape type="rectangle">
    <transform name="to_world">
      <scale x="10" y="5" z="1"/>
      <translate x="0" y="5" z="-5"/>
    </transform>
    <ref id="room"/>
  </shape>

  <!-- the plates, front (rough) to back (near-mirror), each tilted to mirror the lights'
       row towards the camera -->
  <shape type="rectangle">
    <transform name="to_world">
      <scale x="2.1" y="0.42" z="1"/>
      <rotate x="1" angle="-75.4"/>
      <translate x="0" y="0.45" z="1.2"/>
    </transform>
    <bsdf type="roughconductor">
      <string name="material" value="Al"/>
      <string name="distribution" value="ggx"/>
      <float name="alpha" value="0.25"/>
    </bsdf>
  </shape>
  <shape type="rectangle">
    <transform name="to_world">
      <scale x="2.1" y="0.42" z="1"/>
      <rotate x="1" angle="-71.2"/>
      <translate x="0" y="0.85" z="0.2"/>
    </transform>
    <bsdf type="roughconductor">
      <string name="material" value="Al"/>
      <string name="distribution" value="ggx"/>
      <float name="alpha" value="0.08"/>
    </bsdf>
  </shape>
  <shape type="rectangle">
    <transform name="to_world">
      <scale x="2.1" y="0.42" z="1"/>
      <rotate x="1" angle="-66.2"/>
      <translate x="0" y="1.3" z="-0.8"/>
    </transform>
    <bsdf type="roughconductor">
      <string name="material" value="Al"/>
      <string name="distribution" value="ggx"/>
      <float name="alpha" value="0.02"/>
    </bsdf>
  </shape>
  <shape type="rectangle">
    <transform name="to_world">
      <scale x="2.1" y="0.42" z="1"/>
      <rotate x="1" angle="-59.3"/>
      <translate x="0" y="1.8" z="-1.8"/>
    </transform>
    <bsdf type="roughconductor">
      <string name="material" value="Al"/>
      <string name="distribution" value="ggx"/>
      <float name="alpha" value="0.005"/>
    </bsdf>
  </shape>

  <!-- four sphere lights of radius 0.03, 0.1, 0.3 and 0.8, equal power -->
  <shape type="sphere">
    <point name="center" x="-1.8" y="4.2" z="-3"/>
    <float name="radius" value="0.03"/>
    <emitter type="area">
      <rgb name="radiance" value="1667, 1500, 1333"/>
    </emitter>
  </shape>
  <shape type="sphere">
    <point name="center" x="-0.6" y="4.2" z="-3"/>
    <float name="radius" value="0.1"/>
    <emitter type="area">
      <rgb name="radiance" value="135, 150, 165"/>
    </emitter>
  </shape>
  <shape type="sphere">
    <point name="center" x="0.6" y="4.2" z="-3"/>
    <float name="radius" value="0.3"/>
    <emitter type="area">
      <rgb name="radiance" value="15, 16.7, 18.5"/>
    </emitter>
  </shape>
  <shape type="sphere">
    <point name="center" x="2.1" y="4.2" z="-3"/>
    <float name="radius" value="0.8"/>
    <emitter type="area">
      <rgb name="radiance" value="2.6, 2.35, 2.1"/>
    </emitter>
  </shape>
</scene>
