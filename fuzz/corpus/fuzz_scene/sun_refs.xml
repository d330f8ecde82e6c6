<scene version="3.0.0">
  <default name="a" value="0.53"/>
  <integrator type="path"/>
  <bsdf type="roughplastic" id="p"><float name="alpha" value="0.1"/></bsdf>
  <emitter type="directional"><vector name="direction" value="1, -0.01, 0"/><float name="angle" value="$a"/><rgb name="irradiance" value="3, 3, 3"/></emitter>
  <shape type="cube"><ref id="p"/><transform name="to_world"><scale value="2"/><rotate y="1" angle="30"/><translate value="0, -1, 0"/></transform></shape>
</scene>
