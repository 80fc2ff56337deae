<annotation><object><name>2x4 red</name><bndbox><xmin>0</xmin><ymin>0</ymin><xmax>1e300</xmax><ymax>5</ymax></bndbox></object></annotation>
