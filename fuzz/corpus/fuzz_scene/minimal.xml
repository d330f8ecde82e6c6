<scene version="3.0.0">
  <sensor type="perspective">
    <float name="fov" value="40"/>
    <film type="hdrfilm"><integer name="width" value="4"/><integer name="height" value="4"/></film>
  </sensor>
  <shape type="sphere"><point name="center" value="0, 1, 0"/><float name="radius" value="0.5"/>
    <emitter type="area"><rgb name="radiance" value="10, 10, 10"/></emitter></shape>
  <shape type="rectangle"><bsdf type="diffuse"/></shape>
</scene>
