 AML:1.0
-r-
-oÂbotŠ_gus HumO#