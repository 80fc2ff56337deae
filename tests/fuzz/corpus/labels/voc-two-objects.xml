<annotation>
  <filename>photo.jpg</filename>
  <size><width>4000</width><height>3000</height><depth>3</depth></size>
  <object><name>2x4 red</name><difficult>0</difficult>
    <bndbox><xmin>120.5</xmin><ymin>80</ymin><xmax>410</xmax><ymax>300</ymax></bndbox></object>
  <object><name>blue-cube</name><difficult>1</difficult>
    <bndbox><xmin>0</xmin><ymin>0</ymin><xmax>0</xmax><ymax>0</ymax></bndbox></object>
</annotation>
