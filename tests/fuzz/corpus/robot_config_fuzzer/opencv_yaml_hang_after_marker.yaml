%Y&ML:[.0
---%YAML:1.0
-z)-
rot_orso_m: