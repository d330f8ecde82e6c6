<?xml version="1.0"?>
<scene version="3.0.0">
  <shape type="sphere">
    <point name="center" x="0" y="0" z="0"/>
    <float name="radius" value="1"/>
    <bsdf type="velvet"/>
  </shape>
</scene>
