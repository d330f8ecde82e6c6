<scene version="3.0.0">
  <!-- A bitmap texture from a damaged file ($img): one error line, exit 2. -->
  <shape type="rectangle">
    <bsdf type="diffuse">
      <texture type="bitmap" name="reflectance">
        <string name="filename" value="$img"/>
      </texture>
    </bsdf>
  </shape>
</scene>
