<?xml version="1.0"?>
<scene version="3.0.0">
  <shape type="obj">
    <!-- the file does not exist -->
    <string name="filename" value="no_such_mesh.obj"/>
  </shape>
</scene>
