<annotation><object><name>2x4 red</name><bndbox><xmin>0</xmin><ymin>0</ymin><xmax>2147483647</xmax><ymax>5</ymax></bndbox></object></annotation>
