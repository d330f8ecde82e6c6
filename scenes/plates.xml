<?xml version="1.0" encoding="utf-8"?>
<!-- Sphere lights over rough plastic plates (GGX and Beckmann, increasing roughness) on a
     diffuse floor; direct lighting with MIS (one emitter and one BSDF sample per light). -->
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
    <float name="fov" value="40"/>
    <transform name="to_world">
      <lookat origin="0, 3.2, 5.5" target="0, 0, -0.2" up="0, 1, 0"/>
    </transform>
    <sampler type="ldsampler">
      <integer name="sample_count" value="$spp"/>
    </sampler>
    <film type="hdrfilm">
      <integer name="width" value="$width"/>
      <integer name="height" value="$height"/>
      <rfilter type="gaussian"/>
    </film>
  </sensor>

  <bsdf type="twosided" id="floor">
    <bsdf type="diffuse">
      <rgb name="reflectance" value="0.4"/>
    </bsdf>
  </bsdf>

  <shape type="rectangle">
    <transform name="to_world">
      <scale value="6"/>
      <rotate x="1" angle="-90"/>
    </transform>
    <ref id="floor"/>
  </shape>

  <!-- four plates: roughness 0.05, 0.1, 0.2, 0.35 -->
  <shape type="rectangle">
    <transform name="to_world">
      <scale x="0.5" y="0.9" z="1"/>
      <rotate x="1" angle="-90"/>
      <translate x="-1.65" y="0.01" z="0"/>
    </transform>
    <bsdf type="roughplastic">
      <string name="distribution" value="ggx"/>
      <float name="alpha" value="0.05"/>
      <rgb name="diffuse_reflectance" value="0.05, 0.05, 0.3"/>
    </bsdf>
  </shape>
  <shape type="rectangle">
    <transform name="to_world">
      <scale x="0.5" y="0.9" z="1"/>
      <rotate x="1" angle="-90"/>
      <translate x="-0.55" y="0.01" z="0"/>
    </transform>
    <bsdf type="roughplastic">
      <string name="distribution" value="beckmann"/>
      <float name="alpha" value="0.1"/>
      <rgb name="diffuse_reflectance" value="0.05, 0.3, 0.05"/>
    </bsdf>
  </shape>
  <shape type="rectangle">
    <transform name="to_world">
      <scale x="0.5" y="0.9" z="1"/>
      <rotate x="1" angle="-90"/>
      <translate x="0.55" y="0.01" z="0"/>
    </transform>
    <bsdf type="roughplastic">
      <string name="distribution" value="ggx"/>
      <float name="alpha" value="0.2"/>
      <rgb name="diffuse_reflectance" value="0.3, 0.05, 0.05"/>
    </bsdf>
  </shape>
  <shape type="rectangle">
    <transform name="to_world">
      <scale x="0.5" y="0.9" z="1"/>
      <rotate x="1" angle="-90"/>
      <translate x="1.65" y="0.01" z="0"/>
    </transform>
    <bsdf type="roughplastic">
      <string name="distribution" value="beckmann"/>
      <float name="alpha" value="0.35"/>
      <rgb name="diffuse_reflectance" value="0.3, 0.3, 0.3"/>
      <boolean name="nonlinear" value="true"/>
    </bsdf>
  </shape>

  <!-- lights: a small one high up, a large one at the back, one crossing the floor -->
  <shape type="sphere">
    <point name="center" x="-1.0" y="2.0" z="-2.5"/>
    <float name="radius" value="0.12"/>
    <emitter type="area">
      <rgb name="radiance" value="300, 280, 250"/>
    </emitter>
  </shape>
  <shape type="sphere">
    <point name="center" x="1.2" y="1.4" z="-3.2"/>
    <float name="radius" value="0.6"/>
    <emitter type="area">
      <rgb name="radiance" value="12, 14, 18"/>
    </emitter>
  </shape>
  <shape type="sphere">
    <point name="center" x="2.8" y="0.1" z="-1.5"/>
    <float name="radius" value="0.3"/>
    <emitter type="area">
      <rgb name="radiance" value="30, 20, 10"/>
    </emitter>
  </shape>
</scene>
