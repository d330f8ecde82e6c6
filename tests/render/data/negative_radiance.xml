<scene version="3.0.0">
  <default name="L" value="1"/>
  <shape type="sphere"><float name="radius" value="0.5"/>
    <emitter type="area"><rgb name="radiance" value="$L"/></emitter>
  </shape>
</scene>
