// isolated placeholder
