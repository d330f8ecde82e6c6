<?xml version="1.0" encoding="utf-8"?>
<!-- The suite's "studio" (written for Nusselt from a description): large sphere softboxes
     close to diffuse and glossy objects on a diffuse floor, two of them crossing the floor's
     horizon (their centres below their radius: lunes for the floor around them), and
     occluders between lights and floor. Direct lighting with MIS. Large caps near the
     objects: where projected sampling of the light is expected to gain most. -->
<scene version="3.0.0">
  <default name="spp" value="16"/>
  <default name="width" value="240"/>
  <default name="height" value="160"/>
  <default name="bsdf_samples" value="1"/>

  <integrator type="direct">
    <integer name="emitter_samples" value="1"/>
    <integer name="bsdf_samples" value="$bsdf_samples"/>
  </integrator>

  <sensor type="perspective">
    <float name="fov" value="48"/>
    <transform name="to_world">
      <lookat origin="0, 2.6, 6.5" target="0, 0.7, 0" up="0, 1, 0"/>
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

  <bsdf type="diffuse" id="floor">
    <rgb name="reflectance" value="0.6, 0.58, 0.55"/>
  </bsdf>
  <bsdf type="diffuse" id="clay">
    <rgb name="reflectance" value="0.7, 0.45, 0.3"/>
  </bsdf>
  <bsdf type="diffuse" id="stand">
    <rgb name="reflectance" value="0.15, 0.15, 0.15"/>
  </bsdf>

  <!-- floor and a back wall (cyclorama-like) -->
  <shape type="rectangle">
    <transform name="to_world">
      <scale value="9"/>
      <rotate x="1" angle="-90"/>
    </transform>
    <ref id="floor"/>
  </shape>
  <shape type="rectangle">
    <transform name="to_world">
      <scale x="9" y="4" z="1"/>
      <translate x="0" y="4" z="-4"/>
    </transform>
    <ref id="floor"/>
  </shape>

  <!-- softboxes: a key light above left, two crossing the floor (lunes), a fill right -->
  <shape type="sphere">
    <point name="center" x="-1.9" y="2.4" z="0.6"/>
    <float name="radius" value="1.0"/>
    <emitter type="area">
      <rgb name="radiance" value="2.4, 2.3, 2.1"/>
    </emitter>
  </shape>
  <shape type="sphere">
    <point name="center" x="2.4" y="0.5" z="-1.2"/>
    <float name="radius" value="1.1"/>
    <emitter type="area">
      <rgb name="radiance" value="1.2, 1.4, 1.8"/>
    </emitter>
  </shape>
  <shape type="sphere">
    <point name="center" x="-2.6" y="0.3" z="-2.2"/>
    <float name="radius" value="0.8"/>
    <emitter type="area">
      <rgb name="radiance" value="2.0, 1.6, 1.2"/>
    </emitter>
  </shape>
  <shape type="sphere">
    <point name="center" x="1.6" y="2.8" z="2.0"/>
    <float name="radius" value="0.7"/>
    <emitter type="area">
      <rgb name="radiance" value="1.5, 1.5, 1.5"/>
    </emitter>
  </shape>

  <!-- objects: a diffuse ball, a glossy ball, a rough gold ball, a diffuse block -->
  <shape type="sphere">
    <point name="center" x="-0.7" y="0.55" z="0.3"/>
    <float name="radius" value="0.55"/>
    <ref id="clay"/>
  </shape>
  <shape type="sphere">
    <point name="center" x="0.7" y="0.45" z="0.6"/>
    <float name="radius" value="0.45"/>
    <bsdf type="roughplastic">
      <string name="distribution" value="ggx"/>
      <float name="alpha" value="0.12"/>
      <rgb name="diffuse_reflectance" value="0.1, 0.25, 0.5"/>
    </bsdf>
  </shape>
  <shape type="sphere">
    <point name="center" x="0.2" y="0.35" z="1.6"/>
    <float name="radius" value="0.35"/>
    <bsdf type="roughconductor">
      <string name="material" value="Au"/>
      <string name="distribution" value="ggx"/>
      <float name="alpha" value="0.3"/>
    </bsdf>
  </shape>
  <shape type="cube">
    <transform name="to_world">
      <scale x="0.45" y="0.6" z="0.45"/>
      <rotate y="1" angle="30"/>
      <translate x="1.1" y="0.6" z="-1.2"/>
    </transform>
    <ref id="clay"/>
  </shape>

  <!-- occluders: a flag (thin panel) under the key light and a light stand -->
  <shape type="cube">
    <transform name="to_world">
      <scale x="0.5" y="0.02" z="0.4"/>
      <translate x="-1.3" y="1.35" z="0.5"/>
    </transform>
    <ref id="stand"/>
  </shape>
  <shape type="cube">
    <transform name="to_world">
      <scale x="0.03" y="0.9" z="0.03"/>
      <translate x="-0.1" y="0.9" z="-1.0"/>
    </transform>
    <ref id="stand"/>
  </shape>
</scene>
