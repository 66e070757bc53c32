import './ui/styles.css';
import { startApp } from './app/app.ts';

startApp();
