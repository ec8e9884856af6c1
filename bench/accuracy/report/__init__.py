"""The page docs/accuracy.md: one module per section (its text, its figures, its row of the
summary), page.py assembles them."""
