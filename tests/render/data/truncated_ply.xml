<scene version="3.0.0">
  <!-- a binary PLY cut short: one error line naming the file, exit code 2 -->
  <emitter type="constant"/>
  <shape type="ply">
    <string name="filename" value="truncated.ply"/>
  </shape>
</scene>
