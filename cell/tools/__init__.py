"""Development-time tools for the cell model: fitting the arm's collision pieces to the IRB 120's
published meshes and measuring them. Not needed at run time; they read
`../shared/data/irb120/` (see its README) and need the `fit` extra for the decomposition."""
