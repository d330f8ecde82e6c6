<scene version="3.0.0">
  <!-- Mitsuba 3 features as published scenes write them: a moment integrator around path,
       spectra as wavelength:value pairs, a PLY mesh with vertex normals in a shapegroup
       placed twice, the default 50 mm lens, a crop window. -->
  <default name="spp" value="2"/>
  <integrator type="moment">
    <integrator type="path">
      <integer name="max_depth" value="4"/>
      <integer name="rr_depth" value="2"/>
    </integrator>
  </integrator>
  <sensor type="perspective">
    <float name="near_clip" value="0.1"/>
    <transform name="to_world"><lookat origin="0, -6, 3" target="0, 0, 0.5" up="0, 0, 1"/></transform>
    <sampler type="multijitter"><integer name="sample_count" value="$spp"/></sampler>
    <film type="hdrfilm">
      <integer name="width" value="48"/><integer name="height" value="32"/>
      <integer name="crop_offset_x" value="4"/><integer name="crop_width" value="40"/>
    </film>
  </sensor>
  <shape type="rectangle">
    <transform name="to_world"><scale value="5"/></transform>
    <bsdf type="diffuse">
      <spectrum name="reflectance" value="400:0.78, 500:0.78, 600:0.5, 700:0.3"/>
    </bsdf>
  </shape>
  <shape type="shapegroup" id="pyramid">
    <shape type="ply"><string name="filename" value="pyramid.ply"/></shape>
  </shape>
  <shape type="instance"><ref id="pyramid"/>
    <transform name="to_world"><translate x="-1"/></transform></shape>
  <shape type="instance"><ref id="pyramid"/>
    <transform name="to_world"><translate x="1.2"/></transform></shape>
  <shape type="sphere">
    <point name="center" x="0" y="0" z="4"/><float name="radius" value="0.5"/>
    <emitter type="area"><spectrum type="blackbody" name="radiance">
      <float name="temperature" value="3000"/></spectrum></emitter>
  </shape>
</scene>
