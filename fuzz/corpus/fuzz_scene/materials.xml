<scene version="3.0.0">
  <integrator type="path"><integer name="max_depth" value="4"/></integrator>
  <texture type="checkerboard" id="checks">
    <rgb name="color0" value="0.8"/><rgb name="color1" value="0.2"/>
    <transform name="to_uv"><scale x="4" y="2"/><translate x="0.5"/></transform>
  </texture>
  <shape type="rectangle"><bsdf type="diffuse"><ref name="reflectance" id="checks"/></bsdf></shape>
  <shape type="sphere"><float name="radius" value="0.5"/><bsdf type="dielectric">
    <string name="int_ior" value="water"/></bsdf></shape>
  <shape type="cube"><bsdf type="roughdielectric"><float name="alpha" value="0.2"/>
    <string name="distribution" value="ggx"/><boolean name="sample_visible" value="false"/></bsdf></shape>
  <shape type="disk"><bsdf type="thindielectric"/></shape>
  <shape type="rectangle"><bsdf type="mask"><texture type="checkerboard" name="opacity"/>
    <bsdf type="twosided"><bsdf type="roughconductor"><ref name="alpha" id="checks"/></bsdf></bsdf></bsdf>
    <emitter type="area"><ref name="radiance" id="checks"/></emitter></shape>
  <emitter type="spot"><float name="cutoff_angle" value="30"/><float name="beam_width" value="10"/>
    <transform name="to_world"><lookat origin="0, 0, 3" target="0, 0, 0"/></transform></emitter>
</scene>
