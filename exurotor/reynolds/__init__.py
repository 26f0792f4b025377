"""exurotor.reynolds"""
