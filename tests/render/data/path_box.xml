<?xml version="1.0"?>
<!-- A small closed box for the path tracer: diffuse walls, a sphere light, a mirror ball
     and an OBJ tetrahedron. -->
<scene version="3.0.0">
  <integrator type="path">
    <integer name="max_depth" value="6"/>
  </integrator>
  <sensor type="perspective">
    <float name="fov" value="75"/>
    <transform name="to_world">
      <lookat origin="0, 1, 0.95" target="0, 0.9, 0" up="0, 1, 0"/>
    </transform>
    <sampler type="stratified">
      <integer name="sample_count" value="4"/>
    </sampler>
    <film type="hdrfilm">
      <integer name="width" value="64"/>
      <integer name="height" value="64"/>
      <rfilter type="tent"/>
    </film>
  </sensor>
  <bsdf type="diffuse" id="white"><rgb name="reflectance" value="0.7"/></bsdf>
  <shape type="cube">
    <transform name="to_world">
      <translate y="1"/>
    </transform>
    <boolean name="flip_normals" value="true"/>
    <ref id="white"/>
  </shape>
  <shape type="sphere">
    <point name="center" x="0" y="1.7" z="0"/>
    <float name="radius" value="0.15"/>
    <emitter type="area"><rgb name="radiance" value="12"/></emitter>
  </shape>
  <shape type="sphere">
    <point name="center" x="-0.4" y="0.35" z="0"/>
    <float name="radius" value="0.35"/>
    <bsdf type="conductor"><string name="material" value="Ag"/></bsdf>
  </shape>
  <shape type="obj">
    <string name="filename" value="tetra.obj"/>
    <transform name="to_world">
      <scale value="0.4"/>
      <translate x="0.45" y="0" z="0.2"/>
    </transform>
    <bsdf type="plastic"><rgb name="diffuse_reflectance" value="0.6, 0.2, 0.1"/></bsdf>
  </shape>
</scene>
