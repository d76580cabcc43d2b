%YAML:1.0
---
image_width: [[[[[[[[[[[[[[[[1]]]]]]]]]]]]]]]]
image_height: {a: {b: {c: 1}}}
