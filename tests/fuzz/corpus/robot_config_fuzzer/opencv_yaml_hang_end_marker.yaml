robot_name: "x"
...
-x
-y
